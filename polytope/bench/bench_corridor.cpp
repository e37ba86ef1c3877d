// The safe-flight-corridor benchmark (docs/benchmarks.md, "Corridors along a leading path"):
// polytope::corridor on the five maps of ../shared/bench/corridor in paper and large mode, interleaved,
// against DecompUtil's corridors in reference/ (volume per polytope computed here from their halfspaces).
//
//   bench_corridor [--dir DIR] [--repeat N] [--box-half X Y Z] [--margin M] [--stages] [--no-relax]
//                  [--star-cells G]
//
// --no-relax: each polytope's planes as the paper's convexification leaves them (CorridorOptions::relax off),
// for comparing.
// --star-cells: CorridorOptions::star_cells (default 12; 0: every point of each local box flipped).
//
// --stages also prints where the time goes: the median over the runs of each stage (wall ms, summed over
// the polytopes generated), averaged over the five maps.
//
// The timer covers polytope::corridor() whole: sorting the raw cloud into the crop grid, checking the path,
// cropping each local box, generating, shrinking, the overlap LPs and the coverage check. Not inside it:
// reading the files and the independent count of points strictly inside.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "polytope/corridor.hpp"
#include "polytope/corridor_piece.hpp"
#include "polytope/deepest_point.hpp"

namespace poly = topomap::polytope;

namespace {

struct Reference {
  std::size_t polytopes = 0, planes = 0, facets = 0;
  double volume_m3 = 0.0;
};

/// DecompUtil's corridor: "polytope i n" then n lines "nx ny nz d"; volume and facets from the halfspaces.
Reference read_reference(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  Reference r;
  std::string word;
  poly::ConvexHull3 hull;
  std::size_t index = 0, n = 0;
  while (in >> word >> index >> n) {
    if (word != "polytope") throw std::runtime_error(file + ": expected 'polytope i n', found " + word);
    poly::Polytope p;
    p.A.resize(static_cast<Eigen::Index>(n), 3);
    p.b.resize(static_cast<Eigen::Index>(n));
    p.plane_sources.resize(n);
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(n); ++k)
      if (!(in >> p.A(k, 0) >> p.A(k, 1) >> p.A(k, 2) >> p.b(k)))
        throw std::runtime_error(file + ": short row");
    poly::DeepestPointLp lp;
    const poly::DeepestPoint centre = lp.solve(p.A, p.b);
    if (!poly::detail::shrink_polytope(p, 0.0, centre.point, hull))
      throw std::runtime_error(file + ": polytope " + std::to_string(index) + " is empty or unbounded");
    ++r.polytopes;
    r.planes += n;
    r.facets += p.plane_count();
    r.volume_m3 += p.volume();
  }
  return r;
}

struct Row {
  std::size_t polytopes = 0, planes = 0, inside = 0, repairs = 0, generated = 0;
  double ms = 0.0, cpu_ms = 0.0, crop_ms = 0.0, volume_per = 0.0, min_overlap = 0.0;
  bool covered = false;
};

/// CPU time of this thread, ms: on a shared machine the wall time also counts other jobs' time slices.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// The stages of corridor() (wall ms, summed over every polytope generated) in a fixed order.
constexpr int kStages = 14;
const char* const kStageNames[kStages] = {"index+path check",
                                          "crop",
                                          "gen: crop+box pts",
                                          "gen: flip",
                                          "gen: hull",
                                          "gen: convexify",
                                          "gen: redund+verify",
                                          "gen: relax",
                                          "gen: enlarge",
                                          "gen: finish",
                                          "shrink by margin",
                                          "seed overlap LPs",
                                          "seed tests, exits, rest",
                                          "coverage+final LPs"};

std::vector<double> stages_of(const poly::CorridorTimings& t) {
  const poly::Timings& g = t.stages;
  // What no stage timer covers: the seeding tests, exits along the path, generate's call overhead.
  const double rest =
      t.total_ms - t.index_ms - t.crop_ms - g.total_ms - t.shrink_ms - t.overlap_ms - t.check_ms;
  return {t.index_ms,
          t.crop_ms,
          g.crop_ms,
          g.flip_ms,
          g.hull_ms,
          g.convexify_ms,
          g.reduce_verify_repair_ms,
          g.relax_ms,
          g.enlarge_ms,
          g.finish_ms,
          t.shrink_ms,
          t.overlap_ms,
          rest,
          t.check_ms};
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = std::string(TOPOMAP_SHARED_DIR) + "/bench/corridor";
  int repeat = 11;
  poly::CorridorOptions base;
  bool stages = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--dir" && i + 1 < argc) {
      dir = argv[++i];
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--margin" && i + 1 < argc) {
      base.margin = std::atof(argv[++i]);
    } else if (a == "--stages") {
      stages = true;
    } else if (a == "--star-cells" && i + 1 < argc) {
      base.star_cells = std::atoi(argv[++i]);
    } else if (a == "--no-relax") {
      base.relax = false;
    } else if (a == "--box-half" && i + 3 < argc) {
      for (int k = 0; k < 3; ++k) base.box_half[k] = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: bench_corridor [--dir DIR] [--repeat N] [--box-half X Y Z] [--margin M] "
                   "[--stages] [--no-relax] [--star-cells G]\n");
      return 2;
    }
  }
  std::printf(
      "box half (%g, %g, %g) m, margin %g m, planes %s, star cells %d, median of %d runs, modes "
      "interleaved\n",
      base.box_half.x(), base.box_half.y(), base.box_half.z(), base.margin,
      base.relax ? "relaxed" : "as convexified", base.star_cells, repeat);
  std::printf(
      "| map | mode | polytopes | planes | wall ms / CPU ms (crop ms) | path covered | min overlap m | "
      "points inside "
      "| m^3 per polytope | repairs (generated) | DecompUtil (2,2,1) polytopes / facets / m^3 per polytope "
      "|\n");
  const char* modes[] = {"paper", "large"};
  Row sum[2];
  Reference ref_sum;
  std::vector<double> stage_sum[2];
  for (auto& v : stage_sum) v.assign(kStages, 0.0);
  for (int map = 1; map <= 5; ++map) {
    const std::string m = std::to_string(map);
    const std::vector<Eigen::Vector3d> cloud = topomap::io::read_xyz(dir + "/maps/map_" + m + ".xyz").points;
    const std::vector<Eigen::Vector3d> path = topomap::io::read_xyz(dir + "/paths/map_" + m + ".txt").points;
    const Reference ref = read_reference(dir + "/reference/decomputil_map_" + m + ".txt");
    ref_sum.polytopes += ref.polytopes, ref_sum.facets += ref.facets, ref_sum.volume_m3 += ref.volume_m3;
    std::vector<double> ms[2], crop[2], cpu[2];
    std::vector<std::vector<double>> stage_runs[2];
    poly::Corridor result[2];
    for (int r = 0; r < repeat; ++r)
      for (int mode = 0; mode < 2; ++mode) {
        poly::CorridorOptions o = base;
        o.mode = mode == 0 ? poly::Mode::paper : poly::Mode::large;
        const double cpu_start = thread_cpu_ms();
        result[mode] = poly::corridor(cloud, path, o);
        cpu[mode].push_back(thread_cpu_ms() - cpu_start);
        ms[mode].push_back(result[mode].timings.total_ms);
        crop[mode].push_back(result[mode].timings.index_ms + result[mode].timings.crop_ms);
        stage_runs[mode].push_back(stages_of(result[mode].timings));
      }
    for (int mode = 0; mode < 2; ++mode) {
      for (int k = 0; k < kStages; ++k) {
        std::vector<double> v;
        for (const auto& run : stage_runs[mode]) v.push_back(run[static_cast<std::size_t>(k)]);
        stage_sum[mode][static_cast<std::size_t>(k)] += median(v);
      }
      const poly::Corridor& c = result[mode];
      Row row;
      row.polytopes = c.pieces.size();
      row.planes = c.planes;
      row.ms = median(ms[mode]);
      row.cpu_ms = median(cpu[mode]);
      row.crop_ms = median(crop[mode]);
      row.covered = c.path_covered;
      row.min_overlap = c.min_overlap_depth;
      row.inside = poly::points_strictly_inside(c, cloud);
      row.volume_per = c.volume_m3 / static_cast<double>(c.pieces.size());
      row.repairs = c.repairs;
      row.generated = c.timings.generated;
      std::printf(
          "| %d | %s | %zu | %zu | %.1f / %.1f (%.1f) | %s | %.3f | %zu | %.2f | %zu (%zu) | %zu / %zu / "
          "%.2f |\n",
          map, modes[mode], row.polytopes, row.planes, row.ms, row.cpu_ms, row.crop_ms,
          row.covered ? "yes" : "NO", row.min_overlap, row.inside, row.volume_per, row.repairs, row.generated,
          ref.polytopes, ref.facets, ref.volume_m3 / static_cast<double>(ref.polytopes));
      Row& s = sum[mode];
      s.polytopes += row.polytopes, s.planes += row.planes, s.inside += row.inside, s.repairs += row.repairs;
      s.generated += row.generated;
      s.ms += row.ms, s.cpu_ms += row.cpu_ms, s.crop_ms += row.crop_ms, s.volume_per += row.volume_per;
      s.min_overlap = map == 1 ? row.min_overlap : std::min(s.min_overlap, row.min_overlap);
      s.covered = (map == 1 || s.covered) && row.covered;
    }
  }
  for (int mode = 0; mode < 2; ++mode) {
    const Row& s = sum[mode];
    std::printf(
        "| mean | %s | %.1f | %.1f | %.1f / %.1f (%.1f) | %s | %.3f (min) | %zu (total) | %.2f | %zu (%.1f) "
        "| "
        "%.1f / %.1f / %.2f |\n",
        modes[mode], s.polytopes / 5.0, s.planes / 5.0, s.ms / 5.0, s.cpu_ms / 5.0, s.crop_ms / 5.0,
        s.covered ? "all" : "NOT all", s.min_overlap, s.inside, s.volume_per / 5.0, s.repairs,
        s.generated / 5.0, ref_sum.polytopes / 5.0, ref_sum.facets / 5.0,
        ref_sum.volume_m3 / static_cast<double>(ref_sum.polytopes));
  }
  if (stages) {
    std::printf(
        "\n| stage (wall ms, mean over the maps of the median run) | paper | large |\n|---|---|---|\n");
    for (int k = 0; k < kStages; ++k)
      std::printf("| %s | %.2f | %.2f |\n", kStageNames[k], stage_sum[0][static_cast<std::size_t>(k)] / 5.0,
                  stage_sum[1][static_cast<std::size_t>(k)] / 5.0);
  }
  return 0;
}
