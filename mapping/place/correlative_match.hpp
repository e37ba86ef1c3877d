#pragma once
/// \file
/// Correlative scan matching on a bird's-eye grid (after Olson, "Real-time correlative scan matching",
/// 2009): an exhaustive search over x, y and yaw that finds the alignment of two clouds even when the
/// initial guess is off by many metres, as odometry drift makes it at a loop. Its result seeds GICP.

#include <Eigen/Geometry>
#include <vector>

namespace topomap::mapping {

struct CorrelativeOptions {
  double search_xy = 20.0;   ///< half-width of the translation search, metres
  double search_yaw = 0.1;   ///< half-width of the yaw search, radians
  double resolution = 0.5;   ///< fine grid cell, metres (the coarse pass uses 4x this)
  double min_height = -1.2;  ///< points with z in [min_height, max_height] (sensor frame) are used:
  double max_height = 3.0;   ///< above the ground, so that the ground does not match everywhere
  /// The fine pass is skipped (the coarse result returned with its score) when the coarse pass scores
  /// below this: on 4x coarser cells a true alignment scores higher than on the fine ones, so a pair that
  /// fails here would fail the fine score too. 0 always runs the fine pass.
  double min_coarse_score = 0.0;
};

struct CorrelativeResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  double score = 0.0;  ///< in [0, 1]: 1 when every source cell lands on a target cell, 1/2 for beside one
  std::size_t source_cells = 0;
};

/// Searches x, y, yaw around `guess` (roll, pitch and z are kept from the guess).
CorrelativeResult correlative_match(const std::vector<Eigen::Vector3d>& source,
                                    const std::vector<Eigen::Vector3d>& target,
                                    const Eigen::Isometry3d& guess, const CorrelativeOptions& options);

}  // namespace topomap::mapping
