// `topomap build SEQUENCE_DIR --out OUT_DIR`: replays a KITTI-format sequence and builds the map; the
// work is mapping::build_sequence, the console tools/build_frames.
#include <CLI/CLI.hpp>

#include <ctime>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mapping/config/config.hpp"
#include "mapping/pipeline/build_folder.hpp"
#include "mapping/pipeline/build_sequence.hpp"
#include "mapping/pipeline/build_summary.hpp"
#include "tools/build_frames.hpp"
#include "tools/build_signals.hpp"
#include "tools/command_registry.hpp"

namespace topomap::tools {
namespace {

constexpr std::size_t kUnset = std::numeric_limits<std::size_t>::max();
constexpr int kInterruptedExit = 130;  // 128 + SIGINT, as a shell reports a job ended by Ctrl-C

struct BuildOptions {
  std::string sequence, out, poses, config;
  bool estimate_poses = false;
  std::size_t first = 0, last = kUnset;
  bool quiet = false, dump_config = false;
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

/// `--dump-config`: the configuration a build would use (the defaults, or --config's values), every key
/// with its meaning, unit, range and default, as config.yaml beside a map has it.
int dump_config(const BuildOptions& opt) {
  const mapping::MappingConfig config =
      opt.config.empty() ? mapping::MappingConfig() : mapping::load_config(opt.config);
  std::cout << mapping::to_commented_yaml(config);
  return 0;
}

int run(const BuildOptions& opt) {
  if (opt.dump_config) return dump_config(opt);
  if (opt.sequence.empty())
    throw std::invalid_argument("a sequence folder is required: topomap build SEQUENCE_DIR [--out OUT_DIR]");
  install_stop_handlers();  // a signal from here on stops the run at the next check
  mapping::SequenceBuild request;
  request.sequence = opt.sequence;
  const bool default_out = opt.out.empty();
  request.out = default_out ? mapping::default_output_folder(opt.sequence, std::time(nullptr)) : opt.out;
  request.poses = opt.poses;
  request.estimate_poses = opt.estimate_poses;
  request.config_path = opt.config;
  request.first = opt.first;
  if (opt.last != kUnset) request.last = opt.last;
  if (default_out) std::cerr << "output folder: " << request.out << "\n";
  const mapping::SequenceResult result = mapping::build_sequence(request, console_callbacks(opt.quiet));
  if (!result.written) return kInterruptedExit;  // stopped before the first polytope (already said)
  if (default_out) std::cerr << mapping::link_latest(request.out);

  std::cout << mapping::build_summary(nlohmann::json::parse(result.metrics_json), request.out);
  return result.interrupted ? kInterruptedExit : 0;
}

const bool registered = register_command(
    {"build", "replay a KITTI-format sequence and build the deformable topological map", 20,
     [](CLI::App& sub) {
       auto opt = std::make_shared<BuildOptions>();
       sub.add_option(
              "sequence", opt->sequence,
              "KITTI-format sequence folder (velodyne/, poses.txt, ...); required unless --dump-config")
           ->check(CLI::ExistingDirectory);
       sub.add_option("--out", opt->out,
                      "output folder; files of an earlier build there are replaced, others left and named "
                      "(default: results/<sequence folder name>_<YYYY-MM-DD_HH-MM-SS>, with the link "
                      "results/latest pointing at it)");
       sub.add_option("--poses", opt->poses,
                      "KITTI-format poses file (cam0 frame) to use as odometry; the sequence's poses.txt is "
                      "then the ground truth (default: the sequence's poses.txt when it has one, else "
                      "odometry by registration, see the key odometry)")
           ->check(CLI::ExistingFile);
       sub.add_flag(
           "--estimate-poses", opt->estimate_poses,
           "estimate the poses by registration (the key odometry) even when the sequence has "
           "poses.txt, which is then the ground truth they are evaluated against (not with --poses)");
       sub.add_option("--config", opt->config,
                      "YAML configuration (keys, units and ranges: docs/config.md; default: the built-in "
                      "values, which --dump-config prints)")
           ->check(CLI::ExistingFile);
       sub.add_option("--first", opt->first, "first frame (position in the sequence, 0-based)")
           ->check(frame_number());
       sub.add_option("--last", opt->last, "last frame, inclusive (default: the sequence's last)")
           ->check(frame_number())
           ->default_str("");  // the unset marker is no number to show
       sub.add_flag("--quiet", opt->quiet, "no progress line");
       sub.add_flag(
           "--dump-config", opt->dump_config,
           "print the configuration (--config's, or the defaults) as YAML, every key with its meaning, "
           "unit, range and default, and exit");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
}  // namespace topomap::tools
