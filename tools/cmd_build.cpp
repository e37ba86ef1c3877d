// `topomap build SEQUENCE_DIR --out OUT_DIR`: replays a KITTI-format sequence and builds the map; the
// work is mapping::build_sequence, the console tools/build_frames.
#include <CLI/CLI.hpp>

#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "mapping/pipeline/build_sequence.hpp"
#include "tools/build_frames.hpp"
#include "tools/build_signals.hpp"
#include "tools/command_registry.hpp"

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

int run(const BuildOptions& opt) {
  install_stop_handlers();  // a signal from here on stops the run at the next check
  mapping::SequenceBuild request;
  request.sequence = opt.sequence;
  request.out = opt.out;
  request.poses = opt.poses;
  request.config_path = opt.config;
  request.first = opt.first;
  if (opt.last != kUnset) request.last = opt.last;
  const mapping::SequenceResult result = mapping::build_sequence(request, console_callbacks(opt.quiet));
  if (!result.written) return kInterruptedExit;  // stopped before the first polytope (already said)

  const nlohmann::json metrics = nlohmann::json::parse(result.metrics_json);
  std::cout << "frames " << result.frames << ", keyframes " << result.keyframes << ", polytopes "
            << result.polytopes << ", loops " << result.loops << ", edges " << result.edges << ", "
            << result.seconds << " s\n";
  for (const char* key :
       {"ate_odometry_m", "ate_optimized_m", "gt_points_inside_before", "gt_points_inside_after"}) {
    if (metrics.contains(key)) std::cout << key << " " << metrics[key] << "\n";
  }
  std::cout << "wrote " << result.map_path << ", trajectories, config.yaml and metrics.json in " << opt.out
            << "\n";
  return result.interrupted ? kInterruptedExit : 0;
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
