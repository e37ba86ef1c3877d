// The free-space volume of a map file (docs/benchmarks.md, "Union free-space volume"): the product's exact
// decomposition (mapping::union_volume, what `topomap query MAP info` and metrics.json report), timed, and
// with --cgal the same union by CGAL's exact corefinement of the polytope meshes, the reference.
//
//   bench_union_volume MAP.topomap [--repeat N] [--cgal]
//
// Prints one line per method: the union and the sum of the polytopes' volumes (m^3), the overlapping pairs
// and pieces, and the CPU seconds (median over N runs for the decomposition, one run for CGAL); with --cgal
// also the difference. A CGAL failure (it gives up on some real maps) is printed with its message, and the
// exit status is then 2.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <string>
#include <vector>

#include "mapping/geometry/union_volume.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "tests/support/cgal_union.hpp"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

int usage() {
  std::fprintf(stderr, "usage: bench_union_volume MAP.topomap [--repeat N] [--cgal]\n");
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  namespace mp = topomap::mapping;
  if (argc < 2) return usage();
  int repeat = 3;
  bool cgal = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--cgal")) {
      cgal = true;
    } else {
      return usage();
    }
  }
  try {
    const mp::TopoMap map = mp::load_map(argv[1]);
    std::vector<double> seconds;
    mp::UnionVolume u;
    for (int r = 0; r < repeat; ++r) {
      const double start = cpu_seconds();
      u = mp::union_volume(map.polytopes);
      seconds.push_back(cpu_seconds() - start);
    }
    std::nth_element(seconds.begin(), seconds.begin() + repeat / 2, seconds.end());
    std::printf("%s: %zu polytopes, %zu overlapping pairs\n", argv[1], map.polytopes.size(),
                u.overlapping_pairs);
    std::printf("decomposition: union %.6f m^3 (sum %.1f), %zu pieces, %.3f CPU s (median of %d)\n",
                u.volume_m3, u.sum_m3, u.pieces, seconds[static_cast<std::size_t>(repeat / 2)], repeat);
    if (!cgal) return 0;
    const double start = cpu_seconds();
    try {
      const double reference = topomap::testing::cgal_union_volume_m3(map.polytopes);
      std::printf("CGAL corefinement: union %.6f m^3, %.1f CPU s, difference %.2g m^3\n", reference,
                  cpu_seconds() - start, u.volume_m3 - reference);
    } catch (const std::exception& e) {
      std::printf("CGAL corefinement: failed after %.1f CPU s: %s\n", cpu_seconds() - start, e.what());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_union_volume: %s\n", e.what());
    return 1;
  }
  return 0;
}
