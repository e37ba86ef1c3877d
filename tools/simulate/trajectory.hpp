#pragma once
/// \file
/// The path the simulated vehicle drives: lidar poses in the world frame (world = lidar frame of the first
/// simulated pose), from a KITTI poses file or a built-in closed loop.

#include <Eigen/Geometry>
#include <string>

#include "io/kitti_files.hpp"

namespace topomap::simulate {

/// KITTI's calibration of odometry sequences 00-02 (P0..P3 and Tr = T_cam0_velo), as published with the
/// dataset: a realistic, non-identity lidar-to-camera transform.
io::Calibration kitti00_calibration();

/// `../shared/data/kitti/poses/00.txt` beside the source tree or beside the executable's build tree;
/// empty when neither exists.
std::string default_trajectory_path();

/// Frames first .. first + frames - 1 of a KITTI poses file (cam0 frame), as lidar poses
/// T_world_lidar_i = T_lidar_first^-1 * T_lidar_(first+i) with T_lidar = Tr^-1 * T_cam0 * Tr, rotations
/// re-orthonormalised (the file keeps 7 digits). Throws when the file has fewer than first + frames poses.
io::Poses kitti_trajectory(const std::string& path, const Eigen::Isometry3d& T_cam0_velo, std::size_t first,
                           std::size_t frames);

/// A closed loop on flat ground, driven at 8 m/s and sampled at 10 Hz: a 220 m x 100 m rectangle with
/// 20 m corner radii (606 m, 757 frames a lap), laps repeated as often as `frames` needs, so that any
/// sequence longer than one lap revisits its start. Starts at the identity, heading along +x.
io::Poses builtin_loop_trajectory(std::size_t frames);

/// Distance driven up to each pose (first element 0), metres.
std::vector<double> distance_along(const io::Poses& T_world_lidar);

}  // namespace topomap::simulate
