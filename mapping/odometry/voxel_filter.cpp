#include "mapping/odometry/voxel_filter.hpp"

#include "mapping/odometry/cell_hash.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace topomap::mapping {

std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points, double voxel_size,
                                              double min_range, double max_range,
                                              std::vector<std::size_t>* represented) {
  struct Slot {
    std::size_t output;
    double distance_to_centre;
  };
  std::unordered_map<Eigen::Vector3i, Slot, CellHash> voxels;
  voxels.reserve(points.size() / 2 + 1);
  std::vector<Eigen::Vector3d> kept;
  if (represented) represented->clear();
  for (const auto& p : points) {
    const double range = p.norm();
    if (!(range >= min_range && range <= max_range)) continue;
    const Eigen::Vector3d scaled = p / voxel_size;
    const Eigen::Vector3i key(static_cast<int>(std::floor(scaled.x())),
                              static_cast<int>(std::floor(scaled.y())),
                              static_cast<int>(std::floor(scaled.z())));
    const double d = (scaled - key.cast<double>() - Eigen::Vector3d::Constant(0.5)).squaredNorm();
    auto [it, inserted] = voxels.try_emplace(key, Slot{kept.size(), d});
    if (inserted) {
      kept.push_back(p);
      if (represented) represented->push_back(0);
    }
    if (represented) ++(*represented)[it->second.output];
    if (!inserted && d < it->second.distance_to_centre) {
      it->second.distance_to_centre = d;
      kept[it->second.output] = p;
    }
  }
  return kept;
}

}  // namespace topomap::mapping
