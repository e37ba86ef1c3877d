#pragma once
/// \file
/// ICP of a scan onto a VoxelHashMap (point to plane where the map is planar, else point to point):
/// Gauss-Newton on SE(3) in double precision, each correspondence weighted by a Geman-McClure kernel,
/// correspondences found in the 27 voxels around each point (in parallel with TBB). After convergence, how
/// well the geometry constrains each translation direction is measured from the map's local surface normals:
/// a featureless corridor leaves its axis unconstrained, which point-to-point ICP would not notice.

#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "mapping/odometry/voxel_hash_map.hpp"

namespace topomap::mapping {

struct IcpOptions {
  double max_correspondence = 1.0;  ///< metres; farther pairs are ignored
  double kernel_scale = 0.3;        ///< metres; residuals much larger than this weigh little
  /// Each pair weighted by the inverse variance of its residual at the right pose (before the kernel).
  /// A point-to-point pair (a voxel shaped but not planar) holds the offset between the scan point and
  /// the nearest map sample, spread over the map's sampling cell; a point-to-plane pair only the range
  /// noise plus its voxel's own spread about the plane (VoxelHashMap::Neighbour::normal_variance). Plane
  /// pairs then weigh tens of times more, so the map must not call a voxel planar by chance (a few points
  /// of a bush): VoxelHashMap::kMinPlaneMeasurements.
  struct PairVariances {
    double point_to_point = 1.0;  ///< m^2, per axis
    double range_noise = 1.0;     ///< m^2, along the normal
  };
  /// Absent: every pair weighs the same (plain ICP).
  std::optional<PairVariances> variances;
  int max_iterations = 500;
  double convergence = 1e-4;  ///< stop when the update is below this (metres + radians)
  double settled = 1e-3;      ///< after max_iterations, converged if the last update was below this
  /// Metres: an estimate farther than this from the guess has diverged (along a direction no surface
  /// constrains, where the normal equations are near singular) and is reported not converged.
  double max_motion = std::numeric_limits<double>::infinity();
};

struct IcpResult {
  Eigen::Isometry3d T_map_scan = Eigen::Isometry3d::Identity();
  bool converged = false;
  int iterations = 0;
  std::size_t correspondences = 0;  ///< in the last iteration
  /// Weakest over strongest eigenvalue of sum(n n^T) over the final correspondences' surface normals
  /// (translation block of the point-to-plane information): near 0 when some direction of translation
  /// is observed by no surface (a corridor's axis). 0 when no normal could be estimated.
  double constraint_ratio = 0.0;
  Eigen::Matrix3d normal_scatter = Eigen::Matrix3d::Zero();  ///< sum(n n^T) itself, world frame
};

/// Aligns `scan` (sensor frame, metres) onto `map` (world frame) from `guess` (T_map_scan).
IcpResult icp_to_map(const std::vector<Eigen::Vector3d>& scan, const VoxelHashMap& map,
                     const Eigen::Isometry3d& guess, const IcpOptions& options);

}  // namespace topomap::mapping
