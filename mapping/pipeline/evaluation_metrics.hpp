#pragma once
/// \file
/// The trajectory ground-truth entries of metrics.json (docs/formats.md): keyframe and all-frame ATE, the
/// truth of every loop, revisit recall; and the process's peak memory. Internal: it speaks nlohmann::json.

#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "io/kitti_files.hpp"
#include "mapping/model/topo_map.hpp"
#include "mapping/pipeline/map_builder.hpp"

namespace topomap::mapping {

/// A loop whose relative-pose error after optimisation exceeds this is false (loops_false), metres.
inline constexpr double kFalseLoopErrorM = 1.0;

/// Adds ate_keyframes_{odometry,optimized}_m, ate_frames_{odometry,optimized}_m, loop_truth, loops_false,
/// loop_max_error_m, revisit_segments, revisit_segments_closed and revisit_segment_frames for the frames of
/// `run` and the accepted `loops` against `truth` (lidar poses by sequence position).
void add_trajectory_truth_metrics(nlohmann::json& metrics, const TopoMap& map, const FrameRun& run,
                                  const std::vector<std::pair<KeyframeId, KeyframeId>>& loops,
                                  const io::Poses& truth);

/// Peak resident set size of this process so far (getrusage ru_maxrss), MiB.
double peak_rss_mb();

}  // namespace topomap::mapping
