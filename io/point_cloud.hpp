#pragma once
/// \file
/// A scan or a cloud as read from a file: double-precision points plus what reading dropped.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace topomap::io {

/// Points in the frame of the file they came from (for a KITTI scan: the lidar frame), metres.
struct PointCloud {
  std::vector<Eigen::Vector3d> points;
  std::vector<float> intensity;       ///< per point, empty when the format has none
  std::size_t dropped_nonfinite = 0;  ///< points with a NaN or Inf coordinate, not in `points`
};

}  // namespace topomap::io
