#include "mapping/voxel_filter.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace topomap::mapping {

namespace {
struct VoxelKeyHash {
  std::size_t operator()(const Eigen::Vector3i& v) const {
    // Large primes as in the spatial-hash literature (Teschner et al. 2003).
    return static_cast<std::size_t>(static_cast<std::uint64_t>(v.x()) * 73856093u ^
                                    static_cast<std::uint64_t>(v.y()) * 19349669u ^
                                    static_cast<std::uint64_t>(v.z()) * 83492791u);
  }
};
}  // namespace

std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points, double voxel_size,
                                              double min_range, double max_range) {
  struct Slot {
    std::size_t output;
    double distance_to_centre;
  };
  std::unordered_map<Eigen::Vector3i, Slot, VoxelKeyHash> voxels;
  voxels.reserve(points.size() / 2 + 1);
  std::vector<Eigen::Vector3d> kept;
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
    } else if (d < it->second.distance_to_centre) {
      it->second.distance_to_centre = d;
      kept[it->second.output] = p;
    }
  }
  return kept;
}

}  // namespace topomap::mapping
