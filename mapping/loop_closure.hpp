#pragma once
/// \file
/// Loop closure: candidate keyframes near the current one, verified by registering their clouds.

#include <optional>
#include <vector>

#include "mapping/config.hpp"
#include "mapping/topo_map.hpp"

namespace topomap::mapping {

struct LoopClosure {
  KeyframeId old_keyframe = 0, new_keyframe = 0;
  Eigen::Isometry3d T_old_new = Eigen::Isometry3d::Identity();  ///< measured relative pose
  double fitness = 0.0;                                         ///< m^2
};

/// Earlier keyframes (at least loop_min_keyframe_gap ids back) whose estimated position lies within the
/// search radius of `current`'s, nearest first, at most loop_max_candidates.
std::vector<KeyframeId> loop_candidates(const TopoMap& map, KeyframeId current, const MappingConfig& config);

/// Registers `current`'s cloud onto `old`'s, starting from the current pose estimates; accepted when the
/// registration converged with fitness under loop_max_fitness. `fitness_out` receives the fitness
/// whether accepted or not (for logs).
std::optional<LoopClosure> verify_loop(const TopoMap& map, KeyframeId old_keyframe, KeyframeId current,
                                       const MappingConfig& config, double* fitness_out = nullptr);

}  // namespace topomap::mapping
