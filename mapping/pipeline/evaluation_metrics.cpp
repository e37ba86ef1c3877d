#include "mapping/pipeline/evaluation_metrics.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "mapping/pipeline/evaluation.hpp"
#include "mapping/pipeline/evaluation_trajectory.hpp"
#include "mapping/pipeline/revisit.hpp"

namespace topomap::mapping {

void add_trajectory_truth_metrics(nlohmann::json& metrics, const TopoMap& map, const FrameRun& run,
                                  const std::vector<std::pair<KeyframeId, KeyframeId>>& loops,
                                  const io::Poses& truth) {
  metrics["ate_keyframes_odometry_m"] = ate_rmse(map, truth, PoseSet::odometry);
  metrics["ate_keyframes_optimized_m"] = ate_rmse(map, truth, PoseSet::optimised);
  for (const auto& [key, which] : {std::make_pair("ate_frames_odometry_m", PoseSet::odometry),
                                   std::make_pair("ate_frames_optimized_m", PoseSet::optimised)})
    metrics[key] = ate_frames_rmse(
        run.frames,
        frame_poses(map, run.frames, run.T_odom, which, run.odometry_scale, run.odometry_yaw_per_m), truth);

  nlohmann::json per_loop = nlohmann::json::array();
  std::size_t false_loops = 0;
  double max_error = 0.0;
  for (const LoopTruth& loop : loop_truth(map, loops, truth)) {
    per_loop.push_back({{"keyframes", {loop.old_keyframe, loop.new_keyframe}},
                        {"frames", {loop.old_frame, loop.new_frame}},
                        {"true_distance_m", loop.true_distance_m},
                        {"error_m", loop.error_m},
                        {"error_deg", loop.error_deg},
                        {"error_xy_m", loop.error_xy_m},
                        {"error_z_m", loop.error_z_m}});
    if (loop.error_m > kFalseLoopErrorM) ++false_loops;
    max_error = std::max(max_error, loop.error_m);
  }
  metrics["loop_truth"] = std::move(per_loop);
  metrics["loops_false"] = false_loops;
  metrics["loop_max_error_m"] = max_error;

  std::vector<RevisitSegment> segments = revisit_segments(run.frames, truth);
  std::vector<std::size_t> keyframe_frames;
  for (const Keyframe& kf : map.keyframes) keyframe_frames.push_back(kf.frame_index);
  count_segment_loops(segments, keyframe_frames, loops);
  nlohmann::json listed = nlohmann::json::array();
  std::size_t closed = 0;
  for (const RevisitSegment& s : segments) {
    listed.push_back({s.first_frame, s.last_frame, s.loops});
    if (s.loops > 0) ++closed;
  }
  metrics["revisit_segments"] = segments.size();
  metrics["revisit_segments_closed"] = closed;
  metrics["revisit_segment_frames"] = std::move(listed);
}

double peak_rss_mb() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0)
    throw std::runtime_error(std::string("getrusage: ") + std::strerror(errno));
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

}  // namespace topomap::mapping
