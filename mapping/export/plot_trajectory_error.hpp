#pragma once
/// \file
/// `topomap export --plot-trajectory`: the keyframes' position error against ground truth over the
/// distance travelled, odometry and optimised poses, as an SVG line plot (PNG through rsvg-convert).

#include <string>
#include <vector>

#include "mapping/export/map_export_loops.hpp"
#include "mapping/export/map_export_truth.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// One value per keyframe, in keyframe order.
struct TrajectoryErrors {
  std::vector<double> distance_m;   ///< along the true path through the keyframes, from the first
  std::vector<double> odometry_m;   ///< |position - true position|, odometry poses
  std::vector<double> optimised_m;  ///< the same, optimised poses
  double odometry_rmse_m = 0.0;   ///< root mean square of odometry_m: metrics.json's ate_keyframes_odometry_m
  double optimised_rmse_m = 0.0;  ///< of optimised_m: ate_keyframes_optimized_m
};

/// Each pose set is placed in the truth's frame by matching its first keyframe (as ate_rmse does), so the
/// first error is zero and the curve shows how the error grows with the distance travelled.
TrajectoryErrors trajectory_errors(const TopoMap& map, const GroundTruth& truth);

struct PlotStats {
  std::size_t points = 0;      ///< per curve (the map's keyframes)
  std::size_t loop_marks = 0;  ///< vertical lines at the loop closures' newer keyframes
  TrajectoryErrors errors;
};

/// The plot: x the distance travelled (m), y the position error (m), one curve (<polyline
/// class="series">) per pose set with a point per keyframe, a legend with each curve's RMSE (the ATE of
/// metrics.json), a title naming `map_name` and the ground-truth file, and, when `loops` is given, a
/// vertical line (class="loop-mark") at the distance of each loop closure's newer keyframe.
std::string trajectory_error_svg(const TopoMap& map, const GroundTruth& truth, const std::string& map_name,
                                 const LoopPairs* loops, PlotStats& stats);

}  // namespace topomap::mapping
