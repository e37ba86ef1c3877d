#include "mapping/place/loop_closure.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "mapping/odometry/cell_hash.hpp"
#include "mapping/odometry/registration.hpp"
#include "mapping/odometry/voxel_filter.hpp"
#include "mapping/place/correlative_match.hpp"

namespace topomap::mapping {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;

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

Eigen::Vector3i cell_of(const Eigen::Vector3d& p, double cell) {
  return (p / cell).array().floor().cast<int>().matrix();
}
}  // namespace

ScanContextOptions scan_context_options(const MappingConfig& config) {
  ScanContextOptions o;
  o.rings = config.descriptor_rings;
  o.sectors = config.descriptor_sectors;
  o.max_range = config.descriptor_max_range;
  o.sensor_height = config.descriptor_sensor_height;
  return o;
}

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

bool on_closed_stretch(const std::vector<std::pair<KeyframeId, KeyframeId>>& accepted, KeyframeId candidate,
                       KeyframeId current, int stretch) {
  if (stretch <= 0) return false;
  const auto window = static_cast<KeyframeId>(stretch);
  // Loops are accepted in keyframe order, so the recent ones are at the end.
  for (auto it = accepted.rbegin(); it != accepted.rend(); ++it) {
    const auto [old_kf, new_kf] = *it;
    if (new_kf > current) continue;
    const KeyframeId since = current - new_kf;
    if (since > window) break;
    const KeyframeId apart = candidate > old_kf ? candidate - old_kf : old_kf - candidate;
    if (apart <= since + window) return true;
  }
  return false;
}

std::vector<LoopCandidate> gather_loop_candidates(
    const TopoMap& map, const PlaceDatabase* places, KeyframeId current, const MappingConfig& config,
    const std::vector<std::pair<KeyframeId, KeyframeId>>* accepted) {
  std::vector<LoopCandidate> seeded, unseeded;
  const auto seen = [&](KeyframeId k) {
    for (const auto& c : seeded)
      if (c.keyframe == k) return true;
    return false;
  };
  const auto gap = static_cast<KeyframeId>(config.loop_min_keyframe_gap);
  if (places && current >= gap) {
    for (const PlaceMatch& m :
         places->matches(current, current - gap, static_cast<std::size_t>(config.loop_descriptor_neighbours),
                         config.loop_descriptor_max_distance))
      seeded.push_back({m.keyframe, {true, m.match.yaw, m.match.distance}, false});
  }
  for (KeyframeId k : loop_candidates(map, current, config)) {
    if (seen(k)) {
      for (auto& c : seeded)
        if (c.keyframe == k) c.by_position = true;
      continue;
    }
    const ScanContextMatch m = places ? places->compare(current, k) : ScanContextMatch{};
    if (places && m.distance <= config.loop_descriptor_max_distance)
      seeded.push_back({k, {true, m.yaw, m.distance}, true});
    else
      unseeded.push_back({k, {}, true});
  }
  if (accepted) {
    const auto closed = [&](const LoopCandidate& c) {
      return on_closed_stretch(*accepted, c.keyframe, current, config.loop_stretch_keyframes);
    };
    seeded.erase(std::remove_if(seeded.begin(), seeded.end(), closed), seeded.end());
    unseeded.erase(std::remove_if(unseeded.begin(), unseeded.end(), closed), unseeded.end());
  }
  std::stable_sort(seeded.begin(), seeded.end(), [](const LoopCandidate& a, const LoopCandidate& b) {
    return a.seed.descriptor_distance < b.seed.descriptor_distance;
  });
  if (unseeded.size() > static_cast<std::size_t>(config.loop_max_exhaustive))
    unseeded.resize(static_cast<std::size_t>(config.loop_max_exhaustive));
  seeded.insert(seeded.end(), unseeded.begin(), unseeded.end());
  if (seeded.size() > static_cast<std::size_t>(config.loop_max_verifications))
    seeded.resize(static_cast<std::size_t>(config.loop_max_verifications));
  return seeded;
}

std::pair<double, double> inlier_ratio_and_rmse(const std::vector<Eigen::Vector3d>& source,
                                                const std::vector<Eigen::Vector3d>& target,
                                                const Eigen::Isometry3d& T_target_source,
                                                double inlier_distance) {
  if (source.empty()) return {0.0, 0.0};
  // Cells as wide as the inlier distance: a point's inlier partner is in its cell or a neighbour.
  std::unordered_map<Eigen::Vector3i, std::vector<std::uint32_t>, CellHash> grid;
  for (std::size_t i = 0; i < target.size(); ++i)
    grid[cell_of(target[i], inlier_distance)].push_back(static_cast<std::uint32_t>(i));
  const double limit2 = inlier_distance * inlier_distance;
  std::size_t inliers = 0;
  double sum2 = 0.0;
  for (const Eigen::Vector3d& s : source) {
    const Eigen::Vector3d p = T_target_source * s;
    const Eigen::Vector3i c = cell_of(p, inlier_distance);
    double best2 = limit2;
    bool found = false;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(c + Eigen::Vector3i(dx, dy, dz));
          if (it == grid.end()) continue;
          for (std::uint32_t i : it->second) {
            const double d2 = (target[i] - p).squaredNorm();
            if (d2 <= best2) best2 = d2, found = true;
          }
        }
    if (found) ++inliers, sum2 += best2;
  }
  const double ratio = static_cast<double>(inliers) / static_cast<double>(source.size());
  return {ratio, inliers ? std::sqrt(sum2 / static_cast<double>(inliers)) : 0.0};
}

std::optional<LoopClosure> verify_loop(const TopoMap& map, KeyframeId old_keyframe, KeyframeId current,
                                       const LoopSeed& seed, const MappingConfig& config, LoopCheck* check) {
  LoopCheck local;
  LoopCheck& out = check ? *check : local;
  out = LoopCheck{};
  const Keyframe& old_kf = map.keyframes.at(old_keyframe);
  const Keyframe& new_kf = map.keyframes.at(current);
  Eigen::Isometry3d guess = old_kf.T_world_keyframe.inverse() * new_kf.T_world_keyframe;
  CorrelativeOptions search;
  if (seed.from_descriptor) {
    // The same place: keep the estimates' tilt, take the descriptor's yaw, translation from zero.
    const Eigen::Matrix3d& R = guess.linear();
    const double yaw0 = std::atan2(R(1, 0), R(0, 0));
    const Eigen::Matrix3d R_tilt = Eigen::AngleAxisd(-yaw0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
    guess.linear() = Eigen::AngleAxisd(seed.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_tilt;
    guess.translation().setZero();
    search.search_xy = config.loop_descriptor_search_xy;
    search.search_yaw = 1.5 * kTwoPi / config.descriptor_sectors;
  } else {
    // Drift can put the guess metres and degrees off: search x, y and yaw exhaustively.
    const double drift = uncertainty(map, old_keyframe, current, config);
    search.search_xy = std::min(40.0, 3.0 + drift);
    search.search_yaw = std::min(0.5, 0.05 + 0.1 * drift / std::max(config.loop_search_radius, 1.0));
  }
  search.min_coarse_score = config.loop_min_match_score;
  const CorrelativeResult coarse = correlative_match(new_kf.points_local, old_kf.points_local, guess, search);
  out.match_score = coarse.score;
  if (coarse.score < config.loop_min_match_score) {
    out.why_rejected = "correlative match score below loop_min_match_score";
    return std::nullopt;
  }

  // The correlative search was the coarse-to-fine part (2 m, then 0.5 m cells); GICP on 0.5 m voxels
  // settles the alignment in 3D from there.
  RegistrationOptions options;
  options.method = config.registration;
  options.voxel_size = std::max(config.voxel_size, 0.5);
  options.max_correspondence = config.loop_max_correspondence;
  const RegistrationResult fine =
      register_clouds(new_kf.points_local, old_kf.points_local, coarse.T_target_source, options);
  out.fitness = fine.fitness;
  if (!fine.converged) {
    out.why_rejected = "registration did not converge";
    return std::nullopt;
  }
  const auto [ratio, rmse] =
      inlier_ratio_and_rmse(voxel_downsample(new_kf.points_local, options.voxel_size), old_kf.points_local,
                            fine.T_target_source, config.loop_inlier_distance);
  out.inlier_ratio = ratio;
  out.inlier_rmse = rmse;
  if (!(ratio >= config.loop_min_inlier_ratio))
    out.why_rejected = "inlier ratio below loop_min_inlier_ratio";
  else if (!(rmse <= config.loop_max_inlier_rmse))
    out.why_rejected = "inlier RMSE above loop_max_inlier_rmse";
  else if (config.loop_max_fitness > 0.0 && !(fine.fitness <= config.loop_max_fitness))
    out.why_rejected = "fitness above loop_max_fitness";
  if (!out.why_rejected.empty()) return std::nullopt;
  return LoopClosure{old_keyframe, current, fine.T_target_source, fine.fitness};
}

std::optional<LoopClosure> verify_loop(const TopoMap& map, KeyframeId old_keyframe, KeyframeId current,
                                       const MappingConfig& config, double* fitness_out) {
  LoopCheck check;
  auto loop = verify_loop(map, old_keyframe, current, LoopSeed{}, config, &check);
  if (fitness_out) *fitness_out = check.fitness;
  return loop;
}

}  // namespace topomap::mapping
