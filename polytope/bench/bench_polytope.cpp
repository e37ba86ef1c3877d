// Benchmark of polytope::generate on the four scenes of ../shared/bench/polytope and the six real KITTI
// scans of ../shared/data/kitti/scans_6frames: volume, planes, points inside, repairs and the median
// wall-clock and thread-CPU time over N runs, for each hull backend. Prints a Markdown table.
//   bench_polytope [--repeat N] [--mode paper|large] [--shared DIR] [--radius-factor F] [--ground]
//                  [--cloud FILE] [--hull quickhull|qhull] [--scene PREFIX] [--stages]
//                  [--star-cells G] [--large-iterations K] [--box XMIN YMIN ZMIN XMAX YMAX ZMAX]
//                  [--relax | --no-relax] [--no-turn] [--no-split]
// --ground crops the KITTI scans to z in [-2, 1] (the ground inside the box) instead of [-1.5, 1.5].
// --cloud runs one cloud file instead (query at the origin; the default box, or --box's, metres) and prints
// its stage timings.
// --hull runs only that hull backend (default: both, one row each).
// --scene runs only the scenes whose name starts with PREFIX ("kitti", "room").
// --star-cells G builds the star polytope from the nearest point per direction cell (Options::star_cells).
// --relax moves paper mode's planes back out where other planes keep their points out (Options::relax);
// --no-relax leaves them (whichever Options' default is).
// --no-turn: the relaxation moves planes only (Options::turn off). --no-split: no splitting (Options::split).
// --stages prints, below each row, each stage's median wall time (Polytope::timings) over the N runs.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "polytope/polytope.hpp"

namespace {

namespace poly = topomap::polytope;

struct Scene {
  std::string name;
  std::vector<Eigen::Vector3d> points;
  poly::Box box;
};

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::vector<Scene> load_scenes(const std::string& shared, bool ground) {
  std::vector<Scene> scenes;
  for (const char* name : {"sphere", "cuboid", "cross", "room"}) {
    Scene s{name, topomap::io::read_xyz(shared + "/bench/polytope/" + name + ".xyz").points, {}};
    if (s.name == "room") s.box.min.z() = -1.5, s.box.max.z() = 1.5;
    scenes.push_back(std::move(s));
  }
  for (int frame = 0; frame < 6; ++frame) {
    char file[64];
    std::snprintf(file, sizeof file, "/data/kitti/scans_6frames/velodyne/%06d.bin", frame);
    Scene s{"kitti " + std::to_string(frame), {}, {}};
    s.box.min.z() = ground ? -2.0 : -1.5, s.box.max.z() = ground ? 1.0 : 1.5;
    for (const auto& p : topomap::io::read_kitti_bin(shared + file).points)  // in the box, beyond 0.5 m
      if (p.norm() >= 0.5 && (p.array() >= s.box.min.array()).all() && (p.array() <= s.box.max.array()).all())
        s.points.push_back(p);
    scenes.push_back(std::move(s));
  }
  return scenes;
}

/// Points strictly inside every plane (1e-9 m), counted independently of generate()'s verification.
std::size_t points_inside(const poly::Polytope& p, const std::vector<Eigen::Vector3d>& points) {
  return p.count_strictly_inside(points, 1e-9);
}

/// One line of stage medians (wall ms) over the runs' timings.
void print_stages(const std::vector<poly::Timings>& runs) {
  const auto stage = [&](double poly::Timings::*field) {
    std::vector<double> v;
    for (const poly::Timings& t : runs) v.push_back(t.*field);
    return median(v);
  };
  std::printf(
      "  stages, median wall ms: crop %.3f, flip %.3f, hull %.3f, convexify %.3f, reduce_verify_repair %.3f, "
      "relax %.3f, enlarge %.3f, finish %.3f, total %.3f\n",
      stage(&poly::Timings::crop_ms), stage(&poly::Timings::flip_ms), stage(&poly::Timings::hull_ms),
      stage(&poly::Timings::convexify_ms), stage(&poly::Timings::reduce_verify_repair_ms),
      stage(&poly::Timings::relax_ms), stage(&poly::Timings::enlarge_ms), stage(&poly::Timings::finish_ms),
      stage(&poly::Timings::total_ms));
}

void run(const Scene& scene, poly::Options options, int repeat,
         const std::vector<poly::HullBackend>& backends, bool stages) {
  for (poly::HullBackend backend : backends) {
    options.box = scene.box;
    options.hull = backend;
    std::vector<double> wall, cpu;
    std::vector<poly::Timings> timings;
    poly::Polytope result;
    for (int r = 0; r < repeat; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = thread_cpu_ms();
      result = poly::generate(scene.points, Eigen::Vector3d::Zero(), options);
      cpu.push_back(thread_cpu_ms() - cpu_start);
      timings.push_back(result.timings);
      wall.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::printf("| %-8s | %6zu | %-9s | %8.1f | %4zu | %4zu | %zu | %4zu | %7.3f | %7.3f |\n",
                scene.name.c_str(), scene.points.size(),
                backend == poly::HullBackend::qhull ? "qhull" : "quickhull", result.volume(),
                result.plane_count(), result.counts.star_vertices, points_inside(result, scene.points),
                result.counts.repaired_violations, median(wall), median(cpu));
    if (stages) print_stages(timings);
    const poly::Timings& t = result.timings;
    if (scene.name.rfind("file ", 0) == 0)
      std::printf(
          "stages ms (last run): crop %.1f, flip %.1f, hull %.1f, convexify %.1f, reduce_verify_repair %.1f, "
          "relax %.1f, enlarge %.1f, finish %.1f, total %.1f; flipped points %zu\n",
          t.crop_ms, t.flip_ms, t.hull_ms, t.convexify_ms, t.reduce_verify_repair_ms, t.relax_ms,
          t.enlarge_ms, t.finish_ms, t.total_ms, result.counts.flipped_points);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 51;
  std::string shared = TOPOMAP_SHARED_DIR;
  poly::Options options;
  bool ground = false, stages = false;
  std::string cloud, only;
  poly::Box cloud_box;
  std::vector<poly::HullBackend> backends{poly::HullBackend::quickhull, poly::HullBackend::qhull};
  for (int i = 1; i < argc; ++i) {
    ground = ground || !std::strcmp(argv[i], "--ground");
    stages = stages || !std::strcmp(argv[i], "--stages");
    if (!std::strcmp(argv[i], "--relax")) options.relax = true;
    if (!std::strcmp(argv[i], "--no-relax")) options.relax = false;
    if (!std::strcmp(argv[i], "--no-turn")) options.turn = false;
    if (!std::strcmp(argv[i], "--no-split")) options.split = false;
  }
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--radius-factor")) options.radius_factor = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--shared")) shared = argv[i + 1];
    if (!std::strcmp(argv[i], "--cloud")) cloud = argv[i + 1];
    if (!std::strcmp(argv[i], "--box") && i + 6 < argc)
      for (int k = 0; k < 3; ++k)
        cloud_box.min[k] = std::atof(argv[i + 1 + k]), cloud_box.max[k] = std::atof(argv[i + 4 + k]);
    if (!std::strcmp(argv[i], "--scene")) only = argv[i + 1];
    if (!std::strcmp(argv[i], "--star-cells")) options.star_cells = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--large-iterations")) options.large_iterations = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--hull"))
      backends = {std::strcmp(argv[i + 1], "qhull") ? poly::HullBackend::quickhull
                                                    : poly::HullBackend::qhull};
    if (!std::strcmp(argv[i], "--mode"))
      options.mode = std::strcmp(argv[i + 1], "large") ? poly::Mode::paper : poly::Mode::large;
  }
  std::vector<Scene> scenes;
  if (cloud.empty())
    scenes = load_scenes(shared, ground);
  else
    scenes.push_back({"file " + cloud, topomap::io::read_cloud(cloud).points, cloud_box});
  std::printf(
      "mode %s, radius factor %.2f, star cells %d, relax %s, turn %s, split %s, KITTI z in [%.1f, %.1f], %d "
      "runs per "
      "row, median times\n\n",
      options.mode == poly::Mode::large ? "large" : "paper", options.radius_factor, options.star_cells,
      options.relax ? "on" : "off", options.turn ? "on" : "off", options.split ? "on" : "off",
      ground ? -2.0 : -1.5, ground ? 1.0 : 1.5, repeat);
  std::printf(
      "| scene | points | hull | volume m^3 | planes | star vertices | points inside | repaired | wall ms | "
      "cpu ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Scene& s : scenes)
    if (s.name.rfind(only, 0) == 0) run(s, options, repeat, backends, stages);
  return 0;
}
