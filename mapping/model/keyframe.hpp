#pragma once
/// \file
/// A keyframe: a sensor pose kept in the map, with the cloud that polytopes and loop closure use.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace topomap::mapping {

using KeyframeId = std::uint32_t;

struct Keyframe {
  KeyframeId id = 0;
  std::size_t frame_index = 0;  ///< position in the sequence of the frame it was made from (0-based)
  double time = 0.0;            ///< seconds
  Eigen::Isometry3d T_world_keyframe_odometry = Eigen::Isometry3d::Identity();  ///< as the odometry saw it
  Eigen::Isometry3d T_world_keyframe = Eigen::Isometry3d::Identity();           ///< after the last solve
  /// The voxel-downsampled cloud in the keyframe's own lidar frame, metres. Polytopes index into it.
  std::vector<Eigen::Vector3d> points_local;
};

}  // namespace topomap::mapping
