#pragma once
/// \file
/// Scan-to-map lidar odometry after the published KISS-ICP method: each scan is voxel-downsampled to half
/// the map voxel, predicted by constant velocity, registered by robust ICP (point to plane where the map
/// is planar, point to point with a smaller weight elsewhere) onto a voxel-hash local map of real points
/// whose correspondence distance and kernel follow an adaptive threshold, then added to the map, which is
/// cropped to the sensor's range around the new pose.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "mapping/config/config.hpp"
#include "mapping/odometry/adaptive_threshold.hpp"
#include "mapping/odometry/voxel_hash_map.hpp"

namespace topomap::mapping {

class IcpOdometry {
 public:
  explicit IcpOdometry(const MappingConfig& config);

  struct Step {
    Eigen::Isometry3d T_world_scan = Eigen::Isometry3d::Identity();
    bool registered = true;  ///< false: the pose is the constant-velocity prediction, `why` says why
    std::string why;
    /// Not empty when some direction of translation was observed by no surface (a corridor's axis):
    /// the pose then takes the prediction along it and the registration elsewhere.
    std::string degenerate;
    Eigen::Isometry3d T_predicted = Eigen::Isometry3d::Identity();
    double threshold = 0.0;  ///< adaptive threshold used, metres
    int iterations = 0;
    double downsample_seconds = 0.0, registration_seconds = 0.0;  ///< wall time of the stages
  };
  /// Registers one scan (sensor frame, metres). `accept` is asked with the registered pose and may
  /// refuse it (an implausible speed, say) by returning a reason; the prediction is used then.
  template <typename Accept>
  Step add(const std::vector<Eigen::Vector3d>& scan_local, const Accept& accept) {
    Step step = register_scan(scan_local);
    if (step.registered) {
      const std::string why = accept(step.T_world_scan);
      if (!why.empty()) reject(step, why);
    }
    commit(step);
    return step;
  }

  const VoxelHashMap& map() const { return map_; }
  double threshold() const { return threshold_.threshold(); }
  /// Wall seconds the last add() spent adding the scan to the map and cropping it.
  double last_map_update_seconds() const { return last_map_update_seconds_; }

 private:
  Step register_scan(const std::vector<Eigen::Vector3d>& scan_local);
  static void reject(Step& step, const std::string& why);
  void commit(const Step& step);

  double voxel_size_, min_range_, max_range_;
  VoxelHashMap map_;
  AdaptiveThreshold threshold_;
  std::vector<Eigen::Vector3d> frame_;    ///< the scan at map resolution, kept for commit()
  std::vector<std::size_t> represented_;  ///< measured points each point of frame_ stands for
  Eigen::Isometry3d T_world_last_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  ///< T_last_current of the last step
  std::size_t scans_ = 0;
  double last_map_update_seconds_ = 0.0;
};

}  // namespace topomap::mapping
