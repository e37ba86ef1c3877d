#pragma once
/// \file
/// Streams a KITTI odometry sequence folder one frame at a time.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "io/kitti_files.hpp"
#include "io/point_cloud.hpp"

namespace topomap::io {

/// One frame of a sequence.
struct Frame {
  std::size_t index = 0;  ///< frame number (the NNNNNN of velodyne/NNNNNN.bin)
  double time = 0.0;      ///< seconds, from times.txt (or number / 10 Hz)
  std::optional<Eigen::Isometry3d>
      T_world_lidar;  ///< pose of the lidar; world = lidar frame of frame 0's pose
  PointCloud cloud;   ///< points in the lidar frame, metres
};

/// Options for opening a sequence.
struct SequenceOptions {
  std::string
      poses_path;  ///< empty: `DIR/poses.txt` when it exists; otherwise this file (KITTI format, cam0)
  bool poses_in_lidar_frame = false;  ///< the poses file is already T_world_lidar (no calib conversion)
  /// Read no poses at all (poses_path must be empty): the frames carry none, so a builder estimates them.
  bool without_poses = false;
};

/// A KITTI layout: `velodyne/NNNNNN.bin`, optional `poses.txt`, `calib.txt`, `times.txt`.
/// Opening reads the small text files and lists the scans, checking that the counts agree; scans are read
/// only by `read(i)`, so a sequence is never held in memory whole.
/// KITTI's numbering: scan NNNNNN.bin is entry NNNNNN (0-based) of poses.txt and times.txt. The files must
/// have exactly one entry per number up to the last scan's; with gaps in the numbering, scans are paired
/// by number (and a note says so), never by position. Two names of one number (1.bin, 000001.bin), a
/// number beyond 64 bits, or a scan name that is a folder or FIFO is an error.
/// Without `calib.txt`, poses are taken as lidar poses; without `times.txt`, 10 Hz is assumed.
/// Both facts are reported through `notes()` so that a program can print them once.
class KittiSequence {
 public:
  /// Throws IoError naming the file and line for any inconsistency.
  explicit KittiSequence(const std::string& directory, const SequenceOptions& options = {});

  std::size_t size() const { return scan_paths_.size(); }
  bool has_poses() const { return !T_world_lidar_.empty(); }
  const std::string& directory() const { return directory_; }
  /// Poses of the lidar, one per scan, or empty when the sequence has none.
  /// lidar_poses()[i] and times()[i] belong to scan i of the sorted list (scan number scan_number(i)).
  const Poses& lidar_poses() const { return T_world_lidar_; }
  const std::vector<double>& times() const { return times_; }
  const std::optional<Calibration>& calibration() const { return calib_; }
  const std::vector<std::string>& notes() const { return notes_; }
  const std::string& scan_path(std::size_t i) const { return scan_paths_.at(i); }
  std::size_t scan_number(std::size_t i) const { return scan_numbers_.at(i); }

  /// Reads frame i (0-based position in the sorted scan list).
  Frame read(std::size_t i) const;

 private:
  std::string directory_;
  std::vector<std::string> scan_paths_;
  std::vector<std::size_t> scan_numbers_;
  Poses T_world_lidar_;
  std::vector<double> times_;
  std::optional<Calibration> calib_;
  std::vector<std::string> notes_;
};

/// Writes a complete KITTI layout into `directory` (created if needed): the caller adds scans with
/// `write_kitti_bin(scan_path(directory, i), ...)`.
std::string scan_path(const std::string& directory, std::size_t index);

}  // namespace topomap::io
