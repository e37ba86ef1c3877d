// Odometry speed and agreement (docs/benchmarks.md, "Lidar odometry"): runs mapping::ScanOdometry with
// `odometry: icp` and `odometry: gicp` over the same frames of a KITTI-layout sequence, interleaved, and
// prints frames/s (median of the repeats), the motion difference icp vs gicp per frame pair and, when the
// sequence has poses.txt, the KITTI-metric drift of each against it.
//
//   bench_odometry SEQUENCE [--frames N] [--repeats R] [--methods icp,gicp] [--motions FILE]
//   bench_odometry SEQUENCE --ate MAP.topomap
//
// --motions writes each method's frame-to-frame motions of the last repeat, a line each:
// `METHOD I r11 r12 r13 tx r21 r22 r23 ty r31 r32 r33 tz` (T_{I-1}_I, row-major 3x4, metres).
//
// The second form prints the keyframe ATE (odometry and optimised; metrics.json's ate_keyframes_*_m) of
// a map built from a copy of SEQUENCE without its poses.txt (so that `topomap build` estimates the
// odometry), against SEQUENCE's poses.txt.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/kitti_sequence.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/odometry/scan_odometry.hpp"
#include "mapping/pipeline/evaluation.hpp"
#include "mapping/pipeline/kitti_drift.hpp"

namespace {

using topomap::io::Poses;

struct Run {
  Poses poses;
  topomap::mapping::OdometryStats stats;
  std::vector<std::size_t> iterations;  ///< icp: per frame
  double odometry_cpu_seconds = 0.0;    ///< process CPU (all threads) inside add(), reading excluded
};

Run run_method(const topomap::io::KittiSequence& sequence, std::size_t frames, const std::string& method) {
  topomap::mapping::MappingConfig config;
  if (method != "icp" && method != "gicp")
    throw std::invalid_argument("--methods: '" + method + "' is not an odometry method (icp, gicp)");
  config.odometry =
      method == "icp" ? topomap::mapping::OdometryMethod::icp : topomap::mapping::OdometryMethod::gicp;
  topomap::mapping::ScanOdometry odometry(config, [](const std::string& line) { std::cerr << line << "\n"; });
  Run run;
  for (std::size_t i = 0; i < frames; ++i) {
    const topomap::io::Frame frame = sequence.read(i);
    const std::size_t iterations_before = odometry.stats().icp_iterations;
    const std::clock_t cpu_start = std::clock();
    run.poses.push_back(odometry.add(frame.cloud.points, i, frame.time));
    run.odometry_cpu_seconds += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    run.iterations.push_back(odometry.stats().icp_iterations - iterations_before);
  }
  run.stats = odometry.stats();
  return run;
}

void write_motions(const std::string& path, const std::vector<std::string>& methods,
                   const std::map<std::string, Run>& runs, std::size_t frames) {
  std::ofstream out(path);
  out.precision(12);
  for (const auto& m : methods)
    for (std::size_t i = 1; i < frames; ++i) {
      const Poses& poses = runs.at(m).poses;
      const Eigen::Matrix4d T = (poses[i - 1].inverse() * poses[i]).matrix();
      out << m << ' ' << i;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) out << ' ' << T(r, c);
      out << '\n';
    }
  if (!out.flush()) throw std::runtime_error(path + ": cannot write the motions");
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_odometry SEQUENCE [--frames N] [--repeats R] [--methods icp,gicp] "
                 "[--motions FILE]\n";
    return 2;
  }
  const topomap::io::KittiSequence sequence(argv[1]);
  if (argc == 4 && std::string(argv[2]) == "--ate") {
    if (!sequence.has_poses())
      throw std::invalid_argument(std::string(argv[1]) + ": no poses.txt to compare with");
    const topomap::mapping::TopoMap map = topomap::mapping::load_map(argv[3]);
    using topomap::mapping::PoseSet;
    std::printf("%s: %zu keyframes, keyframe ATE odometry %.3f m, optimised %.3f m\n", argv[3],
                map.keyframes.size(), ate_rmse(map, sequence.lidar_poses(), PoseSet::odometry),
                ate_rmse(map, sequence.lidar_poses(), PoseSet::optimised));
    return 0;
  }
  std::size_t frames = sequence.size();
  int repeats = 3;
  std::vector<std::string> methods = {"icp", "gicp"};
  std::string motions_path;
  for (int a = 2; a + 1 < argc; a += 2) {
    const std::string key = argv[a], value = argv[a + 1];
    if (key == "--frames")
      frames = std::min<std::size_t>(frames, std::stoul(value));
    else if (key == "--repeats")
      repeats = std::max(1, std::stoi(value));
    else if (key == "--methods") {
      methods.clear();
      for (std::size_t s = 0; s <= value.size();) {
        const std::size_t e = std::min(value.find(',', s), value.size());
        methods.push_back(value.substr(s, e - s));
        s = e + 1;
      }
    } else if (key == "--motions") {
      motions_path = value;
    } else {
      std::cerr << "bench_odometry: unknown option " << key << "\n";
      return 2;
    }
  }
  std::map<std::string, std::vector<double>> fps, cpu_per_frame;
  std::map<std::string, Run> last;
  for (int r = 0; r < repeats; ++r)
    for (const auto& m : methods) {
      const std::clock_t cpu_start = std::clock();
      last[m] = run_method(sequence, frames, m);
      const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      fps[m].push_back(static_cast<double>(frames) / last[m].stats.seconds);
      const Run& run = last[m];
      const double n = static_cast<double>(frames);
      cpu_per_frame[m].push_back(run.odometry_cpu_seconds / n);
      std::printf(
          "repeat %d %-4s %.2f frames/s (wall, odometry only), %.4f CPU s a frame in the odometry "
          "(%.4f with reading; all threads), %zu failures, local map at most %zu points\n",
          r, m.c_str(), fps[m].back(), run.odometry_cpu_seconds / n, cpu / n, run.stats.failures,
          run.stats.max_map_points);
      if (m == "icp")
        std::printf(
            "  icp stages, wall ms a frame: downsample %.2f, registration %.2f, map update %.2f; "
            "%.1f iterations a frame\n",
            1e3 * run.stats.downsample_seconds / n, 1e3 * run.stats.registration_seconds / n,
            1e3 * run.stats.map_update_seconds / n, static_cast<double>(run.stats.icp_iterations) / n);
    }
  for (const auto& m : methods)
    std::printf("%-4s median %.2f frames/s, %.4f CPU s a frame, over %d runs\n", m.c_str(), median(fps[m]),
                median(cpu_per_frame[m]), repeats);
  if (last.count("icp") && last.count("gicp")) {
    double worst_t = 0.0, worst_r = 0.0;
    for (std::size_t i = 1; i < frames; ++i) {
      const auto motion = [&](const Poses& p) { return p[i - 1].inverse() * p[i]; };
      const Eigen::Isometry3d d = motion(last["gicp"].poses).inverse() * motion(last["icp"].poses);
      const double t = d.translation().norm(),
                   rot = Eigen::AngleAxisd(d.rotation()).angle() * 57.29577951308232;
      worst_t = std::max(worst_t, t);
      worst_r = std::max(worst_r, rot);
      if (frames <= 20)
        std::printf(
            "pair %zu-%zu: icp step %.3f m (%zu iterations), gicp step %.3f m, difference %.2f cm %.4f "
            "deg\n",
            i - 1, i, motion(last["icp"].poses).translation().norm(), last["icp"].iterations[i],
            motion(last["gicp"].poses).translation().norm(), 100.0 * t, rot);
    }
    std::printf("icp vs gicp, worst frame pair: %.2f cm, %.4f deg\n", 100.0 * worst_t, worst_r);
  }
  if (!motions_path.empty()) write_motions(motions_path, methods, last, frames);
  if (sequence.has_poses()) {
    const Poses truth(sequence.lidar_poses().begin(),
                      sequence.lidar_poses().begin() + static_cast<long>(frames));
    for (const auto& m : methods) {
      for (std::size_t i = 1; frames <= 40 && i < frames; ++i) {
        const Eigen::Isometry3d step = last[m].poses[i - 1].inverse() * last[m].poses[i];
        const Eigen::Isometry3d e = (truth[i - 1].inverse() * truth[i]).inverse() * step;
        std::printf("%-4s frame %zu: step %.3f m, error %.2f cm %.4f deg\n", m.c_str(), i,
                    step.translation().norm(), 100.0 * e.translation().norm(),
                    Eigen::AngleAxisd(e.rotation()).angle() * 57.29577951308232);
      }
      const auto drift = topomap::mapping::kitti_drift(truth, last[m].poses);
      std::printf("%-4s drift (KITTI metric, %zu segments): %.3f %% translation, %.5f deg/m rotation\n",
                  m.c_str(), drift.segments, drift.translation_percent, drift.rotation_deg_per_m);
    }
  }
  return 0;
}
