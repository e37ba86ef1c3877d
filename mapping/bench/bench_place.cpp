// Place recognition speed (issue 14): describing a keyframe cloud, and one keyframe's retrieval against
// 1000 and 5000 described keyframes (brute-force ring-key search, then the nearest 10 compared in full
// over every column shift). Clouds: 15 000 random points out to 80 m, heights 0-5 m above the ground.
#include <benchmark/benchmark.h>

#include <random>

#include "mapping/place/ring_key_index.hpp"

namespace {

namespace mp = topomap::mapping;

std::vector<Eigen::Vector3d> random_cloud(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-80.0, 80.0), z(-1.73, 3.3);
  std::vector<Eigen::Vector3d> points(15000);
  for (auto& p : points) p = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
  return points;
}

void BM_DescribeKeyframe(benchmark::State& state) {
  std::mt19937 rng(1);
  const std::vector<Eigen::Vector3d> cloud = random_cloud(rng);
  for (auto _ : state) benchmark::DoNotOptimize(mp::make_scan_context(cloud, mp::ScanContextOptions{}));
}

void BM_RetrieveAmongKeyframes(benchmark::State& state) {
  const auto n = static_cast<mp::KeyframeId>(state.range(0));
  mp::PlaceDatabase places{mp::ScanContextOptions{}};
  std::mt19937 rng(2);
  for (mp::KeyframeId k = 0; k <= n; ++k) places.add(k, random_cloud(rng));
  std::size_t found = 0;
  for (auto _ : state) found += places.matches(n, n - 30, 10, 0.35).size();
  state.counters["keyframes"] = static_cast<double>(n);
  benchmark::DoNotOptimize(found);
}

}  // namespace

BENCHMARK(BM_DescribeKeyframe)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RetrieveAmongKeyframes)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
