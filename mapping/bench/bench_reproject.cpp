// Deformation speed (issue 14): after a pose-graph solve the whole map is re-expressed at the new keyframe
// poses (reproject: a polytope on one keyframe is moved with it; one drawing on keyframes that moved
// apart is rebuilt from its point references) and its edges rebuilt (update_connectivity). Synthetic maps of
// 1000 (40 x 25) and 10 000 (100 x 100) polytopes, each a 10 x 10 x 3 m box cut by 34 ray planes through
// keyframe points (tests/support/synthetic_map). Target: all 1000 reprojected in at most 10 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

#include "mapping/geometry/connectivity.hpp"
#include "mapping/geometry/reproject.hpp"
#include "tests/support/synthetic_map.hpp"

namespace {

namespace mp = topomap::mapping;

const mp::TopoMap& synthetic(int polytopes) {
  static std::map<int, mp::TopoMap> maps;
  auto it = maps.find(polytopes);
  if (it == maps.end()) {
    mp::SyntheticMapOptions options;
    options.columns = polytopes == 1000 ? 40 : 100;
    options.rows = polytopes / options.columns;
    options.ray_planes = 34;
    options.extra_points = 30;
    options.drift_yaw_rad = 0.001;
    it = maps.emplace(polytopes, mp::make_synthetic_map(options)).first;
  }
  return it->second;
}

/// The map's keyframe poses with keyframes from `first` on moved by a loop correction: 0.5 m and
/// 1 degree about the first moved keyframe (what a loop closing at the end of the run does to them).
topomap::io::Poses corrected(const mp::TopoMap& map, std::size_t first) {
  topomap::io::Poses poses;
  for (const auto& kf : map.keyframes) poses.push_back(kf.T_world_keyframe);
  if (first >= poses.size()) return poses;
  const Eigen::Isometry3d pivot = poses[first];
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.linear() = Eigen::AngleAxisd(0.0175, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  delta.translation() = Eigen::Vector3d(0.5, -0.3, 0.0);
  const Eigen::Isometry3d correction = pivot * delta * pivot.inverse();
  for (std::size_t k = first; k < poses.size(); ++k) poses[k] = correction * poses[k];
  return poses;
}

/// Alternates between two pose sets, so that every iteration really moves the polytopes.
void reproject_between(benchmark::State& state, std::size_t first_moved) {
  const mp::TopoMap& base = synthetic(static_cast<int>(state.range(0)));
  mp::TopoMap map = base;
  const topomap::io::Poses before = corrected(base, base.keyframes.size());
  const topomap::io::Poses after = corrected(base, first_moved);
  bool flip = false;
  std::size_t violated = 0;
  for (auto _ : state) {
    const mp::ReprojectStats stats = mp::reproject(map, flip ? before : after);
    violated += stats.polytopes_violated;
    flip = !flip;
  }
  state.counters["polytopes"] = static_cast<double>(map.polytopes.size());
  state.counters["violated"] = static_cast<double>(violated);
}

void BM_ReprojectAll(benchmark::State& state) {
  reproject_between(state, 0);
}
void BM_ReprojectAfterLoopMovingHalf(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  reproject_between(state, n / 2);
}

/// Every polytope also draws on the previous keyframe (config neighbour_keyframes: 1) and every keyframe
/// moves by its own small motion, as after a real solve: all polytopes are rebuilt from their references.
void BM_ReprojectAllRebuilt(benchmark::State& state) {
  mp::TopoMap map = synthetic(static_cast<int>(state.range(0)));
  for (auto& polytope : map.polytopes) {
    if (polytope.anchor > 0) polytope.source_keyframes.push_back(polytope.anchor - 1);
  }
  topomap::io::Poses before, after;
  for (const auto& kf : map.keyframes) {
    Eigen::Isometry3d nudge = Eigen::Isometry3d::Identity();
    nudge.translation() = Eigen::Vector3d(1e-3 * static_cast<double>(kf.id % 7), 0.0, 0.0);
    before.push_back(kf.T_world_keyframe);
    after.push_back(nudge * kf.T_world_keyframe);
  }
  bool flip = false;
  std::size_t rebuilt = 0;
  for (auto _ : state) {
    rebuilt += mp::reproject(map, flip ? before : after).polytopes_rebuilt;
    flip = !flip;
  }
  state.counters["rebuilt_per_run"] =
      static_cast<double>(rebuilt) / static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}

void BM_UpdateConnectivity(benchmark::State& state) {
  mp::TopoMap map = synthetic(static_cast<int>(state.range(0)));
  mp::reproject(map, corrected(map, map.keyframes.size() / 2));
  std::size_t edges = 0;
  for (auto _ : state) edges = mp::update_connectivity(map, 0.01).edges;
  state.counters["edges"] = static_cast<double>(edges);
}

/// After a loop that moves the second half of the keyframes: only the polytopes that moved more than
/// 0.01 m (the default connectivity_update_threshold) have their pairs tested, as after a solve.
void BM_UpdateConnectivityMovedHalf(benchmark::State& state) {
  mp::TopoMap map = synthetic(static_cast<int>(state.range(0)));
  const mp::ReprojectStats moved = mp::reproject(map, corrected(map, map.keyframes.size() / 2));
  std::vector<bool> changed(map.polytopes.size());
  for (std::size_t k = 0; k < changed.size(); ++k) changed[k] = moved.displacement_m[k] > 0.01;
  const mp::TopoMap before = map;
  std::size_t pairs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    map.edges = before.edges;
    state.ResumeTiming();
    pairs = mp::update_connectivity_of(map, 0.01, changed).box_pairs;
  }
  state.counters["pairs_tested"] = static_cast<double>(pairs);
}

}  // namespace

BENCHMARK(BM_ReprojectAll)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReprojectAfterLoopMovingHalf)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReprojectAllRebuilt)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UpdateConnectivity)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UpdateConnectivityMovedHalf)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
