#include "mapping/voxel_hash_map.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace topomap::mapping {

VoxelHashMap::VoxelHashMap(double voxel_size, std::size_t max_points_per_voxel)
    : voxel_size_(voxel_size), max_per_voxel_(max_points_per_voxel) {
  if (!(voxel_size > 0.0) || !std::isfinite(voxel_size) || max_points_per_voxel == 0)
    throw std::invalid_argument(
        "VoxelHashMap: voxel size must be positive and finite, points per voxel >= 1");
}

Eigen::Vector3i VoxelHashMap::voxel_of(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d s = p / voxel_size_;
  return {static_cast<int>(std::floor(s.x())), static_cast<int>(std::floor(s.y())),
          static_cast<int>(std::floor(s.z()))};
}

void VoxelHashMap::add(const std::vector<Eigen::Vector3d>& points_world) {
  for (const auto& p : points_world) {
    std::vector<Eigen::Vector3d>& voxel = voxels_[voxel_of(p)];
    if (voxel.size() >= max_per_voxel_) continue;
    if (voxel.empty()) voxel.reserve(max_per_voxel_);
    voxel.push_back(p);
    ++points_;
  }
}

void VoxelHashMap::crop(const Eigen::Vector3d& centre, double radius) {
  const double r2 = radius * radius;
  for (auto it = voxels_.begin(); it != voxels_.end();) {
    if ((it->second.front() - centre).squaredNorm() > r2) {
      points_ -= it->second.size();
      it = voxels_.erase(it);
    } else {
      ++it;
    }
  }
}

VoxelHashMap::Neighbour VoxelHashMap::nearest(const Eigen::Vector3d& query,
                                              double max_squared_distance) const {
  Neighbour best;
  double best_d2 = max_squared_distance;
  const Eigen::Vector3i centre = voxel_of(query);
  // Distances (m) from the query to the lower and upper faces of its voxel along each axis: a neighbour
  // voxel farther than the best point found so far cannot hold a nearer one and is not looked up.
  const Eigen::Vector3d below = query - centre.cast<double>() * voxel_size_;
  const Eigen::Vector3d above = Eigen::Vector3d::Constant(voxel_size_) - below;
  const auto visit = [&](const Eigen::Vector3i& offset) {
    double gap2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double gap = offset(k) < 0 ? below(k) : offset(k) > 0 ? above(k) : 0.0;
      gap2 += gap * gap;
    }
    if (gap2 >= best_d2) return;
    const auto it = voxels_.find(centre + offset);
    if (it == voxels_.end()) return;
    for (const auto& p : it->second) {
      const double d2 = (p - query).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best.point = p;
        best.voxel = it->first;
        best.squared_distance = d2;
      }
    }
  };
  visit(Eigen::Vector3i::Zero());  // the query's own voxel first: its best point prunes the others
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if (dx != 0 || dy != 0 || dz != 0) visit(Eigen::Vector3i(dx, dy, dz));
  return best;
}

const std::vector<Eigen::Vector3d>& VoxelHashMap::voxel_points(const Eigen::Vector3i& voxel) const {
  static const std::vector<Eigen::Vector3d> kNone;
  const auto it = voxels_.find(voxel);
  return it == voxels_.end() ? kNone : it->second;
}

std::vector<Eigen::Vector3d> VoxelHashMap::all_points() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points_);
  for (const auto& [key, voxel] : voxels_) out.insert(out.end(), voxel.begin(), voxel.end());
  return out;
}

}  // namespace topomap::mapping
