#include "mapping/loop_closure.hpp"

#include <algorithm>

#include "mapping/correlative_match.hpp"
#include "mapping/registration.hpp"

namespace topomap::mapping {

namespace {
/// Odometry path length from keyframe `from` to keyframe `to`, metres.
double path_between(const TopoMap& map, KeyframeId from, KeyframeId to) {
  double length = 0.0;
  for (KeyframeId k = from; k < to; ++k) {
    length += (map.keyframes[k + 1].T_world_keyframe_odometry.translation() -
               map.keyframes[k].T_world_keyframe_odometry.translation())
                  .norm();
  }
  return length;
}

/// How far apart two keyframes' estimates may be from the truth: drift grows with the path between them.
double uncertainty(const TopoMap& map, KeyframeId old_keyframe, KeyframeId current,
                   const MappingConfig& config) {
  return config.loop_drift_fraction * path_between(map, old_keyframe, current);
}
}  // namespace

std::vector<KeyframeId> loop_candidates(const TopoMap& map, KeyframeId current, const MappingConfig& config) {
  const Eigen::Vector3d p = map.keyframes.at(current).T_world_keyframe.translation();
  std::vector<std::pair<double, KeyframeId>> near;
  const auto gap = static_cast<KeyframeId>(config.loop_min_keyframe_gap);
  // Path lengths accumulated backwards from the current keyframe, so the search is linear in keyframes.
  double path = 0.0;
  for (KeyframeId k = current; k-- > 0;) {
    path += (map.keyframes[k + 1].T_world_keyframe_odometry.translation() -
             map.keyframes[k].T_world_keyframe_odometry.translation())
                .norm();
    if (k + gap > current) continue;
    const double d = (map.keyframes[k].T_world_keyframe.translation() - p).norm();
    if (d <= config.loop_search_radius + config.loop_drift_fraction * path) near.emplace_back(d, k);
  }
  std::sort(near.begin(), near.end());
  std::vector<KeyframeId> out;
  for (const auto& [d, k] : near) {
    if (out.size() >= static_cast<std::size_t>(config.loop_max_candidates)) break;
    out.push_back(k);
  }
  return out;
}

std::optional<LoopClosure> verify_loop(const TopoMap& map, KeyframeId old_keyframe, KeyframeId current,
                                       const MappingConfig& config, double* fitness_out) {
  const Keyframe& old_kf = map.keyframes.at(old_keyframe);
  const Keyframe& new_kf = map.keyframes.at(current);
  const Eigen::Isometry3d guess = old_kf.T_world_keyframe.inverse() * new_kf.T_world_keyframe;
  if (fitness_out) *fitness_out = -1.0;
  // Drift can put the guess metres and degrees off: search x, y and yaw exhaustively first.
  CorrelativeOptions search;
  const double drift = uncertainty(map, old_keyframe, current, config);
  search.search_xy = std::min(40.0, 3.0 + drift);
  search.search_yaw = std::min(0.5, 0.05 + 0.1 * drift / std::max(config.loop_search_radius, 1.0));
  const CorrelativeResult coarse = correlative_match(new_kf.points_local, old_kf.points_local, guess, search);
  if (coarse.score < config.loop_min_match_score) return std::nullopt;

  RegistrationOptions options;
  options.method = config.registration;
  options.voxel_size = std::max(config.voxel_size, 0.5);
  options.max_correspondence = config.loop_max_correspondence;
  const RegistrationResult fine =
      register_clouds(new_kf.points_local, old_kf.points_local, coarse.T_target_source, options);
  if (fitness_out) *fitness_out = fine.fitness;
  if (!fine.converged || !(fine.fitness <= config.loop_max_fitness)) return std::nullopt;
  return LoopClosure{old_keyframe, current, fine.T_target_source, fine.fitness};
}

}  // namespace topomap::mapping
