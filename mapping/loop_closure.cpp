#include "mapping/loop_closure.hpp"

#include <algorithm>

#include "mapping/registration.hpp"

namespace topomap::mapping {

std::vector<KeyframeId> loop_candidates(const TopoMap& map, KeyframeId current, const MappingConfig& config) {
  const Eigen::Vector3d p = map.keyframes.at(current).T_world_keyframe.translation();
  std::vector<std::pair<double, KeyframeId>> near;
  const auto gap = static_cast<KeyframeId>(config.loop_min_keyframe_gap);
  for (KeyframeId k = 0; k + gap <= current; ++k) {
    const double d = (map.keyframes[k].T_world_keyframe.translation() - p).norm();
    if (d <= config.loop_search_radius) near.emplace_back(d, k);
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
  RegistrationOptions options;
  options.method = config.registration;
  options.voxel_size = std::max(config.voxel_size, 0.5);
  // Coarse then fine: the first pass pulls in an estimate that drift has moved by metres.
  options.max_correspondence = 4.0 * config.loop_max_correspondence;
  RegistrationResult coarse = register_clouds(new_kf.points_local, old_kf.points_local, guess, options);
  options.max_correspondence = config.loop_max_correspondence;
  RegistrationResult fine =
      register_clouds(new_kf.points_local, old_kf.points_local, coarse.T_target_source, options);
  if (fitness_out) *fitness_out = fine.fitness;
  if (!fine.converged || !(fine.fitness <= config.loop_max_fitness)) return std::nullopt;
  return LoopClosure{old_keyframe, current, fine.T_target_source, fine.fitness};
}

}  // namespace topomap::mapping
