#include "mapping/odometry/voxel_hash_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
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

namespace {
/// Beyond 2^30 voxels from the origin (a query from a diverged registration, never a point of a map) a
/// voxel index saturates, so that it and its neighbours (+-1) stay ints; NaN goes to the lowest corner.
constexpr double kIndexLimit = 1073741824.0;
int voxel_index(double scaled) {
  if (std::isnan(scaled)) return -static_cast<int>(kIndexLimit);
  return static_cast<int>(std::clamp(std::floor(scaled), -kIndexLimit, kIndexLimit));
}
}  // namespace

Eigen::Vector3i VoxelHashMap::voxel_of(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d s = p / voxel_size_;
  return {voxel_index(s.x()), voxel_index(s.y()), voxel_index(s.z())};
}

/// The shape of a voxel's points from their scatter (eigenvalues l0 <= l1 <= l2): fewer than
/// kMinShapePoints, or a line (l1 < kMinSpread l2: one scan ring crossing the voxel, whose direction
/// says nothing about the surface), is no shape; a plane (l0 < kMaxFlatness l1, and enough measured points
/// in the voxel) gives its normal.
void VoxelHashMap::Voxel::update_shape() {
  constexpr double kMaxFlatness = 0.1;
  constexpr double kMinSpread = 0.1;
  normal.setZero();
  normal_variance = 0.0;
  shaped = false;
  if (points.size() < kMinShapePoints) return;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : points) C.noalias() += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(C);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  if (!(ev(2) > 0.0) || ev(1) < kMinSpread * ev(2)) return;
  shaped = true;
  if (measured >= kMinPlaneMeasurements && ev(0) <= kMaxFlatness * ev(1)) {
    normal = eig.eigenvectors().col(0).normalized();
    normal_variance = std::max(0.0, ev(0)) / static_cast<double>(points.size());
  }
}

std::vector<VoxelHashMap::Voxel*> VoxelHashMap::store(const std::vector<Eigen::Vector3d>& points_world,
                                                      const std::vector<std::size_t>* represented) {
  if (represented && represented->size() != points_world.size())
    throw std::invalid_argument("VoxelHashMap::add: one count of measured points is needed per point");
  std::vector<Voxel*> changed;  // pointers stay valid: unordered_map does not move its elements
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    Voxel& voxel = voxels_[voxel_of(points_world[i])];
    const std::size_t before = voxel.measured;
    voxel.measured =
        represented ? std::min(kMinPlaneMeasurements, before + (*represented)[i]) : kMinPlaneMeasurements;
    if (voxel.points.size() < max_per_voxel_) {
      if (voxel.points.empty()) voxel.points.reserve(max_per_voxel_);
      voxel.points.push_back(points_world[i]);
      ++points_;
      changed.push_back(&voxel);
    } else if (voxel.measured != before) {
      changed.push_back(&voxel);
    }
  }
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  return changed;
}

// Without the scan they came from, the points are all that is known of a voxel: no measured-points rule.
void VoxelHashMap::add(const std::vector<Eigen::Vector3d>& points_world) {
  for (Voxel* voxel : store(points_world, nullptr)) voxel->update_shape();
}

void VoxelHashMap::add(const std::vector<Eigen::Vector3d>& points_world,
                       const std::vector<std::size_t>& represented) {
  for (Voxel* voxel : store(points_world, &represented)) voxel->update_shape();
}

void VoxelHashMap::crop(const Eigen::Vector3d& centre, double radius) {
  const double r2 = radius * radius;
  for (auto it = voxels_.begin(); it != voxels_.end();) {
    if ((it->second.points.front() - centre).squaredNorm() > r2) {
      points_ -= it->second.points.size();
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
  // A voxel `n` steps away along an axis starts (n - 1) voxels past the query's voxel face.
  const auto visit = [&](const Eigen::Vector3i& offset) {
    double gap2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const int n = std::abs(offset(k));
      const double gap = n == 0 ? 0.0 : (offset(k) < 0 ? below(k) : above(k)) + (n - 1) * voxel_size_;
      gap2 += gap * gap;
    }
    if (gap2 >= best_d2) return;
    const auto it = voxels_.find(centre + offset);
    if (it == voxels_.end()) return;
    for (const auto& p : it->second.points) {
      const double d2 = (p - query).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best.point = p;
        best.voxel = it->first;
        best.squared_distance = d2;
        best.normal = it->second.normal;
        best.normal_variance = it->second.normal_variance;
        best.shaped = it->second.shaped;
      }
    }
  };
  visit(Eigen::Vector3i::Zero());  // the query's own voxel first: its best point prunes the others
  // Then its 26 neighbours, and no farther (after KISS-ICP). Searching up to 3 rings (342 voxels) while
  // the adaptive threshold was still large took twice the odometry's CPU a frame on the real KITTI scans
  // and moved no frame pair's difference to GICP by more than 0.4 cm, 0.01 deg (docs/benchmarks.md).
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if (dx != 0 || dy != 0 || dz != 0) visit(Eigen::Vector3i(dx, dy, dz));
  return best;
}

const std::vector<Eigen::Vector3d>& VoxelHashMap::voxel_points(const Eigen::Vector3i& voxel) const {
  static const std::vector<Eigen::Vector3d> kNone;
  const auto it = voxels_.find(voxel);
  return it == voxels_.end() ? kNone : it->second.points;
}

Eigen::Vector3d VoxelHashMap::voxel_normal(const Eigen::Vector3i& voxel) const {
  const auto it = voxels_.find(voxel);
  return it == voxels_.end() ? Eigen::Vector3d::Zero() : it->second.normal;
}

std::vector<Eigen::Vector3d> VoxelHashMap::all_points() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points_);
  for (const auto& [key, voxel] : voxels_) out.insert(out.end(), voxel.points.begin(), voxel.points.end());
  return out;
}

}  // namespace topomap::mapping
