#pragma once
/// \file
/// Lidar odometry by registration, for sequences without poses: each scan is registered to a local map
/// made of the last few registered scans, starting from a constant-velocity guess.

#include <Eigen/Geometry>
#include <deque>
#include <vector>

#include "mapping/config.hpp"

namespace topomap::mapping {

class ScanOdometry {
 public:
  explicit ScanOdometry(const MappingConfig& config) : config_(config) {}

  /// Pose of this scan in the frame of the first scan. `scan_local`: lidar frame, metres.
  Eigen::Isometry3d add(const std::vector<Eigen::Vector3d>& scan_local);

  std::size_t failed_registrations() const { return failed_; }

 private:
  static constexpr std::size_t kLocalMapScans = 5;
  MappingConfig config_;
  std::deque<std::vector<Eigen::Vector3d>> local_map_world_;  ///< downsampled scans, odometry frame
  Eigen::Isometry3d T_world_last_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  ///< T_last_current of the last step
  std::size_t scans_ = 0, failed_ = 0;
};

}  // namespace topomap::mapping
