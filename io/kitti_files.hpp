#pragma once
/// \file
/// The text files of a KITTI odometry sequence: poses, calibration and timestamps.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace topomap::io {

/// A trajectory. C++17's aligned `new` makes std::vector safe for Eigen's fixed-size types.
using Poses = std::vector<Eigen::Isometry3d>;

/// Reads a KITTI poses file: one pose per line, the top 3x4 of a 4x4 matrix, row-major.
/// Each pose is T_0_i (frame i to frame 0) in whatever frame the file uses (KITTI ground truth: cam0).
/// Throws IoError naming the line for a line without exactly 12 finite numbers, a 3x3 block that is not a
/// rotation (orthonormal within 1e-4, det +1), or a translation beyond 1e7 m (10,000 km).
Poses read_kitti_poses(const std::string& path);

/// The poses in the same format, one line each, 9 significant digits or more.
std::string kitti_poses_text(const Poses& poses);
/// Writes kitti_poses_text atomically; throws IoError naming the file.
void write_kitti_poses(const std::string& path, const Poses& poses);

/// KITTI calib.txt: camera projections P0..P3 (3x4) and Tr (velodyne to cam0, T_cam0_velo).
struct Calibration {
  Eigen::Matrix<double, 3, 4> P[4];
  Eigen::Isometry3d T_cam0_velo = Eigen::Isometry3d::Identity();
};

/// Reads calib.txt (`P0: 12 numbers` ... `Tr: 12 numbers`). Missing `Tr` is an error; missing P* are
/// left at zero. A key given twice (`Tr:` and `Tr_velo_to_cam:` count as one) is an error naming both
/// lines; Tr is checked as a pose is.
Calibration read_kitti_calib(const std::string& path);
void write_kitti_calib(const std::string& path, const Calibration& calib);

/// Reads times.txt: one timestamp per line, seconds, non-decreasing.
std::vector<double> read_kitti_times(const std::string& path);
void write_kitti_times(const std::string& path, const std::vector<double>& times);

/// Camera-frame poses to lidar-frame poses: T_world_lidar_i = Tr^-1 * T_cam0_cami * Tr.
Poses camera_to_lidar_poses(const Poses& T_cam0_cami, const Eigen::Isometry3d& T_cam0_velo);
/// The inverse conversion: T_cam0_cami = Tr * T_world_lidar_i * Tr^-1.
Poses lidar_to_camera_poses(const Poses& T_world_lidar, const Eigen::Isometry3d& T_cam0_velo);

}  // namespace topomap::io
