#pragma once
/// \file
/// The vehicle's path resampled by distance, with a spatial index answering "how far is the road?".

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "io/kitti_files.hpp"
#include "tools/simulate/footprint.hpp"

namespace topomap::simulate {

/// A place on the path: sensor position and the horizontal driving direction, world frame.
struct PathSample {
  Eigen::Vector3d position;
  Eigen::Vector2d tangent;  ///< unit, x-y plane
  Eigen::Vector3d up;       ///< the sensor's z axis there (from the pose the sample was interpolated after)
  double along = 0.0;       ///< distance driven from the first pose, metres (negative before it)
  Eigen::Vector2d left() const { return {-tangent.y(), tangent.x()}; }
};

/// Samples every `step` metres of driven distance, extended by `extension` metres straight on before the
/// first and after the last pose along the sensor's heading, so that the first and last scans see a
/// furnished world too.
std::vector<PathSample> sample_path(const io::Poses& T_world_lidar, double step, double extension);

/// Nearest-sample queries on a hash grid of path samples (x-y only).
class PathIndex {
 public:
  PathIndex(const std::vector<PathSample>& samples, double cell_size);
  /// Smallest distance from the footprint to any sample, or `limit` if none is closer than `limit`.
  double distance_to_path(const Footprint& footprint, double limit) const;

 private:
  static std::uint64_t key(int ix, int iy) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
           static_cast<std::uint32_t>(iy);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector2d>> cells_;
};

}  // namespace topomap::simulate
