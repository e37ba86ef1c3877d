#include "mapping/scan_odometry.hpp"

#include "mapping/registration.hpp"
#include "mapping/voxel_filter.hpp"

namespace topomap::mapping {

Eigen::Isometry3d ScanOdometry::add(const std::vector<Eigen::Vector3d>& scan_local) {
  const std::vector<Eigen::Vector3d> scan = voxel_downsample(
      scan_local, config_.odometry_voxel_size, config_.min_point_range, config_.max_point_range);
  Eigen::Isometry3d T_world_current = T_world_last_ * velocity_;
  if (scans_ > 0) {
    std::vector<Eigen::Vector3d> target;
    for (const auto& s : local_map_world_) target.insert(target.end(), s.begin(), s.end());
    RegistrationOptions options;
    options.method = config_.registration;
    options.voxel_size = config_.odometry_voxel_size;
    options.max_correspondence = 1.0;
    const RegistrationResult r = register_clouds(scan, target, T_world_current, options);
    if (r.converged) {
      T_world_current = r.T_target_source;
    } else {
      ++failed_;  // keep the constant-velocity prediction; counted and reported by the caller
    }
  }
  std::vector<Eigen::Vector3d> scan_world;
  scan_world.reserve(scan.size());
  for (const auto& p : scan) scan_world.push_back(T_world_current * p);
  local_map_world_.push_back(std::move(scan_world));
  if (local_map_world_.size() > kLocalMapScans) local_map_world_.pop_front();
  velocity_ = scans_ > 0 ? T_world_last_.inverse() * T_world_current : Eigen::Isometry3d::Identity();
  T_world_last_ = T_world_current;
  ++scans_;
  return T_world_current;
}

}  // namespace topomap::mapping
