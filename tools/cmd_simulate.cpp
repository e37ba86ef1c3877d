// `topomap simulate`: writes a simulated KITTI-format sequence with ground truth.
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "tools/command_registry.hpp"
#include "tools/option_checks.hpp"
#include "tools/simulate/simulator.hpp"

namespace {

using topomap::simulate::SimulationOptions;

void print_progress(std::size_t done, std::size_t total) {
  // On a terminal the line is rewritten in place twice a second; in a log a line every 5 seconds.
  static const bool terminal = isatty(fileno(stdout)) != 0;
  static auto last_line = std::chrono::steady_clock::now();
  const auto now = std::chrono::steady_clock::now();
  if (!terminal && done < total && now - last_line < std::chrono::seconds(5)) return;
  last_line = now;
  std::cout << (terminal ? "\r" : "") << "simulate: frame " << done << " of " << total
            << (terminal && done < total ? "" : "\n") << std::flush;
}

/// Counts and seeds: digits only (so that "1.5" or "1e3" is refused saying what was expected, not with
/// CLI11's "Could not convert"), then topomap::tools::finite_in(lo, hi, unit).
CLI::Validator whole_in(double lo, double hi, const std::string& unit = "") {
  const CLI::Validator range = topomap::tools::finite_in(lo, hi, unit);
  const std::string described = range.get_description();
  return CLI::Validator(
      [range, described](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return "'" + text + "' is not a whole number; expected digits only, " + described;
        return range(text);
      },
      described);
}

int run(const SimulationOptions& options) {
  topomap::simulate::SimulationCallbacks callbacks;
  callbacks.note = [](const std::string& message) { std::cout << "simulate: " << message << "\n"; };
  callbacks.progress = print_progress;
  std::cout << "simulate: " << options.frames << " frames, " << options.lidar << ", seed " << options.seed
            << " -> " << options.out_dir << "\n";
  const auto s = topomap::simulate::simulate_sequence(options, callbacks);
  std::printf("simulate: trajectory %s, frames %zu..%zu, %.0f m driven\n", s.trajectory_source.c_str(),
              options.first, options.first + s.frames - 1, s.path_length);
  if (s.height_conflicts > 0)
    std::printf(
        "simulate: heights reconciled: %zu pose pairs of the trajectory in height conflict, %zu left; "
        "largest "
        "correction %.2f m\n",
        s.height_conflicts, s.height_conflicts_left, s.largest_height_correction_m);
  std::printf(
      "simulate: world %zu objects, %zu triangles, ground in %zu passes; %zu surface samples at %.2f m\n",
      s.objects, s.triangles, s.ground_passes, s.surface_points, options.surface_spacing);
  std::printf(
      "simulate: odometry drift (KITTI metric, %zu segments): %.2f %% translation, %.4f deg/m rotation\n",
      s.drift.segments, s.drift.translation_percent, s.drift.rotation_deg_per_m);
  std::printf("simulate: %zu points; world %.2f s, scans %.2f s on %u threads (%.1f frames/s)\n", s.points,
              s.seconds_world, s.seconds_scans, s.threads, static_cast<double>(s.frames) / s.seconds_scans);
  std::printf(
      "simulate: wrote %s (velodyne/, calib.txt, times.txt, poses.txt, poses_odometry.txt, world.json, "
      "world_surface.ply)\n",
      options.out_dir.c_str());
  return 0;
}

const bool registered = topomap::tools::register_command(
    {"simulate",
     "write a simulated KITTI-format sequence with ground truth (world, poses, drifting odometry)", 20,
     [](CLI::App& sub) {
       auto opt = std::make_shared<SimulationOptions>();
       // Ranges (simulator.hpp, docs/simulator.md): frames far beyond KITTI 00's 4541 poses, seeds a double
       // holds exactly, and surface spacings that keep the sample count in memory.
       sub.add_option("--out", opt->out_dir, "output folder (KITTI layout)")->required();
       sub.add_option("--frames", opt->frames, "number of frames (10 Hz)")
           ->capture_default_str()
           ->check(whole_in(1, static_cast<double>(topomap::simulate::kMaxFrames), "frames"));
       sub.add_option("--first", opt->first, "first frame of the trajectory to use")
           ->capture_default_str()
           ->check(whole_in(0, static_cast<double>(topomap::simulate::kMaxFrames), "frames"));
       sub.add_option("--trajectory", opt->trajectory_path,
                      "KITTI poses file (cam0 frame) or 'builtin' for the built-in loop; default: "
                      "../shared/data/kitti/poses/00.txt when present, else the built-in loop");
       sub.add_option("--lidar", opt->lidar, "sensor model")
           ->capture_default_str()
           ->check(CLI::IsMember({"vlp16", "hdl64"}));
       sub.add_option("--seed", opt->seed, "random seed of world, noise and drift")
           ->capture_default_str()
           ->check(whole_in(0, 1e15));
       sub.add_option("--threads", opt->threads, "ray-casting threads (0: all cores)")
           ->capture_default_str()
           ->check(whole_in(0, topomap::simulate::kMaxThreads, "threads"));
       sub.add_option("--surface-spacing", opt->surface_spacing,
                      "spacing of world_surface.ply samples, metres")
           ->capture_default_str()
           ->check(topomap::tools::finite_in(topomap::simulate::kMinSurfaceSpacing,
                                             topomap::simulate::kMaxSurfaceSpacing, "m"));
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
