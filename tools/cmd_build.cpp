// `topomap build SEQUENCE_DIR --out OUT_DIR`: replays a KITTI-format sequence and builds the map.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>

#include "io/kitti_sequence.hpp"
#include "mapping/config.hpp"
#include "mapping/keyframe_manager.hpp"
#include "mapping/scan_odometry.hpp"
#include "tools/build_frames.hpp"
#include "tools/build_outputs.hpp"
#include "tools/build_signals.hpp"
#include "tools/command_registry.hpp"

namespace fs = std::filesystem;

namespace topomap::tools {
namespace {

constexpr std::size_t kUnset = std::numeric_limits<std::size_t>::max();
constexpr int kInterruptedExit = 130;  // 128 + SIGINT, as a shell reports a job ended by Ctrl-C

struct BuildOptions {
  std::string sequence, out, poses, config;
  std::size_t first = 0, last = kUnset;
  bool quiet = false;
};

/// A frame position: plain decimal digits, at most 9 of them. CLI11 would turn "-1" into 2^64 - 1 and
/// "1e30" into a conversion error without saying what a frame number is.
CLI::Validator frame_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
          return "'" + text + "' is not a frame number (0 to 999999999, a position in the sequence)";
        return "";
      },
      "FRAME");
}

/// The frame range [first, last] the options select; throws std::invalid_argument when it is empty or
/// outside the sequence, saying how many frames the sequence has.
std::pair<std::size_t, std::size_t> frame_range(const BuildOptions& opt, const io::KittiSequence& sequence) {
  const std::size_t n = sequence.size();
  const std::string has =
      opt.sequence + " has " + std::to_string(n) + " frames (0.." + std::to_string(n - 1) + ")";
  if (opt.first >= n) throw std::invalid_argument("--first " + std::to_string(opt.first) + ": " + has);
  if (opt.last != kUnset && opt.last >= n)
    throw std::invalid_argument("--last " + std::to_string(opt.last) + ": " + has);
  const std::size_t last = opt.last == kUnset ? n - 1 : opt.last;
  if (opt.first > last)
    throw std::invalid_argument("--first " + std::to_string(opt.first) + " is after --last " +
                                std::to_string(last) + " (" + has + ")");
  return {opt.first, last};
}

/// Why a run that made no polytope failed, with the counts and the first reason.
std::string nothing_made(const BuildOptions& opt, const FrameRun& run, const mapping::MappingStats& stats,
                         const std::string& first_event) {
  std::string why = "no polytope was made from " + opt.sequence + ": " + std::to_string(run.frames.size()) +
                    " frames used, " + std::to_string(run.unreadable) + " unreadable, " +
                    std::to_string(run.unobserved) + " observed too little, " +
                    std::to_string(run.out_of_memory) + " too large for memory; " +
                    std::to_string(stats.polytope_failures) + " polytope generations failed";
  if (!first_event.empty())
    why += "; first: " + first_event;
  else if (!run.first_skip.empty())
    why += "; first: " + run.first_skip;
  return why + ". Nothing was written; the previous outputs in " + opt.out + " are unchanged";
}

int run(const BuildOptions& opt) {
  install_stop_handlers();  // a signal from here on stops the run at the next check
  const mapping::MappingConfig config =
      opt.config.empty() ? mapping::MappingConfig() : mapping::load_config(opt.config);
  io::SequenceOptions seq_options;
  seq_options.poses_path = opt.poses;
  const io::KittiSequence sequence(opt.sequence, seq_options);
  for (const auto& note : sequence.notes()) std::cerr << "note: " << note << "\n";
  // With --poses, the sequence's own poses.txt (if any) is the ground truth.
  std::optional<io::KittiSequence> truth;
  if (!opt.poses.empty() && fs::exists(fs::path(opt.sequence) / "poses.txt")) truth.emplace(opt.sequence);
  if (!sequence.has_poses())
    std::cerr << "note: no poses: odometry from " << (config.odometry == "icp" ? "icp" : config.registration)
              << " registration\n";
  const auto [first, last] = frame_range(opt, sequence);
  const BuildOutputs outputs = output_paths(opt.out);
  prepare_output_folder(outputs);

  std::string first_event;
  mapping::KeyframeManager manager(config, [&](const std::string& line) {
    if (first_event.empty()) first_event = line;
    if (!opt.quiet) std::cerr << "\n" << line << "\n";
  });
  mapping::ScanOdometry scan_odometry(config);
  const FrameRun run = run_frames(sequence, first, last, config, scan_odometry, manager, opt.quiet);
  manager.finish();
  const mapping::MappingStats& stats = manager.stats();
  if (run.unreadable + run.unobserved + run.out_of_memory > 0) {
    std::cerr << "skipped " << run.unreadable + run.unobserved + run.out_of_memory << " of "
              << last - first + 1 << " frames: " << run.unreadable << " unreadable, " << run.unobserved
              << " observed too little, " << run.out_of_memory << " too large for memory\n";
  }
  mapping::TopoMap& map = manager.map();
  if (map.polytopes.empty()) {
    // A map without a single polytope is worth less than the one it would replace.
    if (run.interrupted) {
      std::cerr << "interrupted before the first polytope: nothing written, the previous outputs in "
                << opt.out << " are unchanged\n";
      return kInterruptedExit;
    }
    throw std::runtime_error(nothing_made(opt, run, stats, first_event));
  }
  if (run.interrupted)
    std::cerr << "interrupted: writing the map of the " << run.frames.size() << " frames processed\n";

  map.source = fs::absolute(opt.sequence).string();
  map.configuration_yaml = mapping::to_yaml(config);
  write_map_and_trajectories(outputs, map, run, sequence.calibration());
  nlohmann::json metrics =
      run_metrics(map, stats, run, sequence.has_poses() ? nullptr : &scan_odometry.stats(),
                  truth && truth->has_poses() ? &truth->lidar_poses() : nullptr);
  bool interrupted = run.interrupted;
  if (truth && truth->has_poses()) {
    if (interrupted) {
      std::cerr << "ground-truth evaluation skipped: interrupted\n";
    } else if (!add_ground_truth_metrics(metrics, map, *truth, opt.sequence)) {
      std::cerr << "interrupted: ground-truth evaluation stopped; its figures are left out of metrics.json\n";
      interrupted = true;
      metrics["interrupted"] = true;
    }
  }
  write_metrics(outputs, metrics);
  std::cout << "frames " << run.frames.size() << ", keyframes " << map.keyframes.size() << ", polytopes "
            << map.polytopes.size() << ", loops " << stats.loops_accepted << ", edges " << map.edges.size()
            << ", " << run.seconds << " s\n";
  for (const char* key :
       {"ate_odometry_m", "ate_optimized_m", "gt_points_inside_before", "gt_points_inside_after"}) {
    if (metrics.contains(key)) std::cout << key << " " << metrics[key] << "\n";
  }
  std::cout << "wrote " << outputs.map << ", trajectories, config.yaml and metrics.json in " << opt.out
            << "\n";
  return interrupted ? kInterruptedExit : 0;
}

const bool registered = register_command(
    {"build", "replay a KITTI-format sequence and build the deformable topological map", 20,
     [](CLI::App& sub) {
       auto opt = std::make_shared<BuildOptions>();
       sub.add_option("sequence", opt->sequence, "KITTI-format sequence folder (velodyne/, poses.txt, ...)")
           ->required()
           ->check(CLI::ExistingDirectory);
       sub.add_option("--out", opt->out, "output folder")->required();
       sub.add_option("--poses", opt->poses, "KITTI-format poses file to use as odometry (cam0 frame)")
           ->check(CLI::ExistingFile);
       sub.add_option("--config", opt->config,
                      "YAML configuration (see config.yaml in an output folder; keys and ranges in "
                      "docs/formats.md)")
           ->check(CLI::ExistingFile);
       sub.add_option("--first", opt->first, "first frame (position in the sequence, 0-based)")
           ->check(frame_number());
       sub.add_option("--last", opt->last, "last frame, inclusive (default: the sequence's last)")
           ->check(frame_number());
       sub.add_flag("--quiet", opt->quiet, "no progress line");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
}  // namespace topomap::tools
