// Map file and query speed on a synthetic map of 1000 polytopes (a 40 x 25 serpentine of boxes cut by
// 34 ray planes each, 300 referenced obstacle points per keyframe): save, load + index, connected, path,
// contains, one overlap LP, and rebuilding all edges.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "mapping/geometry/connectivity.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/query/map_query.hpp"
#include "tests/support/synthetic_map.hpp"

namespace {

namespace mp = topomap::mapping;

const mp::TopoMap& thousand_polytopes() {
  static const mp::TopoMap map = [] {
    mp::SyntheticMapOptions options;
    options.columns = 40;
    options.rows = 25;
    options.ray_planes = 34;
    options.extra_points = 300;
    options.drift_yaw_rad = 0.001;
    return mp::make_synthetic_map(options);
  }();
  return map;
}

std::string map_path() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() / "bench_map_query.topomap").string();
    mp::save_map(p, thousand_polytopes());
    return p;
  }();
  return path;
}

void BM_SaveMap(benchmark::State& state) {
  const std::string path = map_path() + ".save";
  for (auto _ : state) mp::save_map(path, thousand_polytopes());
  state.counters["file_bytes"] = static_cast<double>(std::filesystem::file_size(path));
  state.counters["bytes_per_polytope"] = static_cast<double>(std::filesystem::file_size(path)) / 1000.0;
  std::filesystem::remove(path);
}

void BM_LoadMapAndIndex(benchmark::State& state) {
  const std::string path = map_path();
  for (auto _ : state) {
    const mp::TopoMap map = mp::load_map(path);
    const mp::MapIndex index(map);
    benchmark::DoNotOptimize(index.components());
  }
  state.counters["polytopes"] = static_cast<double>(thousand_polytopes().polytopes.size());
  state.counters["edges"] = static_cast<double>(thousand_polytopes().edges.size());
}

void BM_Connected(benchmark::State& state) {
  const mp::MapIndex index(thousand_polytopes());
  std::mt19937 random(1);
  std::uniform_int_distribution<mp::PolytopeId> id(0, 999);
  std::size_t waypoints = 0, queries = 0;
  for (auto _ : state) {
    const mp::FreePath path = index.path_between(id(random), id(random));
    waypoints += path.waypoints.size();
    ++queries;
  }
  state.counters["mean_waypoints"] = static_cast<double>(waypoints) / static_cast<double>(queries);
}

void BM_Path(benchmark::State& state) {
  const mp::TopoMap& map = thousand_polytopes();
  const mp::MapIndex index(map);
  std::mt19937 random(2);
  std::uniform_int_distribution<std::size_t> id(0, 999);
  for (auto _ : state) {
    const mp::FreePath path =
        index.path(map.polytopes[id(random)].interior_world, map.polytopes[id(random)].interior_world);
    benchmark::DoNotOptimize(path.length_m);
  }
}

void BM_Contains(benchmark::State& state) {
  const mp::MapIndex index(thousand_polytopes());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> x(-5.0, 317.0), y(-5.0, 197.0), z(-1.5, 1.5);
  for (auto _ : state) benchmark::DoNotOptimize(index.containing({x(random), y(random), z(random)}));
}

void BM_OverlapLp(benchmark::State& state) {
  const mp::TopoMap& map = thousand_polytopes();
  topomap::polytope::DeepestPointLp lp;
  for (auto _ : state) benchmark::DoNotOptimize(mp::overlap(map.polytopes[10], map.polytopes[11], lp).depth);
  state.counters["planes_each"] = static_cast<double>(map.polytopes[10].planes.size());
}

void BM_UpdateConnectivity(benchmark::State& state) {
  mp::TopoMap map = thousand_polytopes();
  for (auto _ : state) benchmark::DoNotOptimize(mp::update_connectivity(map, 0.05).edges);
}

}  // namespace

BENCHMARK(BM_SaveMap)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_LoadMapAndIndex)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Connected)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Path)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Contains)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OverlapLp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdateConnectivity)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
