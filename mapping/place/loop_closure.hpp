#pragma once
/// \file
/// Loop closure: candidate keyframes for the current one, from its position estimate and from its place
/// descriptor (mapping/place/ring_key_index.hpp), verified by registering their clouds.

#include <optional>
#include <string>
#include <vector>

#include "mapping/config/config.hpp"
#include "mapping/model/topo_map.hpp"
#include "mapping/place/ring_key_index.hpp"

namespace topomap::mapping {

struct LoopClosure {
  KeyframeId old_keyframe = 0, new_keyframe = 0;
  Eigen::Isometry3d T_old_new = Eigen::Isometry3d::Identity();  ///< measured relative pose
  double fitness = 0.0;                                         ///< m^2
};

/// Where verification starts. A descriptor match says "the same place, turned by yaw": the translation is
/// searched around zero within loop_descriptor_search_xy and the yaw within a sector and a half of
/// `yaw`, whatever the estimates say. Without one, the drifted estimates are the guess and x, y and yaw
/// are searched exhaustively, as wide as the drift since the old keyframe may have grown.
struct LoopSeed {
  bool from_descriptor = false;
  double yaw = 0.0;                  ///< radians, new keyframe's rotation in the old one's frame
  double descriptor_distance = 1.0;  ///< in [0, 1]
};

struct LoopCandidate {
  KeyframeId keyframe = 0;
  LoopSeed seed;
  bool by_position = false;  ///< also within the position search radius
};

/// What verification measured, for the log; -1 where it did not get that far.
struct LoopCheck {
  double match_score = -1.0, fitness = -1.0, inlier_ratio = -1.0, inlier_rmse = -1.0;
  std::string why_rejected;  ///< "" when accepted
};

/// Earlier keyframes (at least loop_min_keyframe_gap ids back) whose estimated position lies within the
/// search radius of `current`'s, nearest first, at most loop_max_candidates.
std::vector<KeyframeId> loop_candidates(const TopoMap& map, KeyframeId current, const MappingConfig& config);

/// The candidates to verify for `current`, at most loop_max_verifications: those the descriptor matches
/// (by ring-key retrieval, or position candidates whose descriptors match), best descriptor distance
/// first, then at most loop_max_exhaustive position candidates without a descriptor match, nearest first.
/// `places` may be null (loop_descriptor off): position candidates only, unseeded.
/// `accepted` (may be null): the loops accepted so far as (old, new) pairs; candidates on a stretch one of
/// them already ties to `current`'s (on_closed_stretch) are left out before the budget is applied.
std::vector<LoopCandidate> gather_loop_candidates(
    const TopoMap& map, const PlaceDatabase* places, KeyframeId current, const MappingConfig& config,
    const std::vector<std::pair<KeyframeId, KeyframeId>>* accepted = nullptr);

/// True when a loop (old O, new C) of `accepted` has current - C in [0, stretch] and |candidate - O| <=
/// (current - C) + stretch: `candidate` lies on the old stretch that loop already tied to the one
/// `current` is on (forward or reverse revisit), so verifying it would add a near-duplicate constraint.
/// False for stretch 0. Looks only at the loops of the last `stretch` keyframes (the end of `accepted`).
bool on_closed_stretch(const std::vector<std::pair<KeyframeId, KeyframeId>>& accepted, KeyframeId candidate,
                       KeyframeId current, int stretch);

/// Registers `current`'s cloud onto `old`'s: a correlative search from `seed` (see LoopSeed) on 2 m then
/// 0.5 m cells, then GICP on max(voxel_size, 0.5 m) voxels; accepted when registration converged and
/// the inlier gate holds (loop_inlier_distance, loop_min_inlier_ratio, loop_max_inlier_rmse; and
/// loop_max_fitness when it is not 0). `check` receives the figures whether accepted or not.
std::optional<LoopClosure> verify_loop(const TopoMap& map, KeyframeId old_keyframe, KeyframeId current,
                                       const LoopSeed& seed, const MappingConfig& config,
                                       LoopCheck* check = nullptr);

/// verify_loop without a descriptor seed; `fitness_out` receives the fitness (-1 when not registered).
std::optional<LoopClosure> verify_loop(const TopoMap& map, KeyframeId old_keyframe, KeyframeId current,
                                       const MappingConfig& config, double* fitness_out = nullptr);

/// Of `source` transformed by `T_target_source`, the fraction within `inlier_distance` of a `target`
/// point and the RMSE of those distances (metres); (0, 0) for an empty source. Linear in the points.
std::pair<double, double> inlier_ratio_and_rmse(const std::vector<Eigen::Vector3d>& source,
                                                const std::vector<Eigen::Vector3d>& target,
                                                const Eigen::Isometry3d& T_target_source,
                                                double inlier_distance);

/// The descriptor options of `config`.
ScanContextOptions scan_context_options(const MappingConfig& config);

}  // namespace topomap::mapping
