#include "mapping/pipeline/build_sequence.hpp"

#include <filesystem>
#include <stdexcept>

#include "mapping/pipeline/build_folder.hpp"
#include "mapping/pipeline/build_outputs.hpp"
#include "mapping/pipeline/evaluation_metrics.hpp"

namespace fs = std::filesystem;

namespace topomap::mapping {

namespace {

/// The frame range [first, last] of the request; throws std::invalid_argument when it is empty or outside
/// the sequence, saying how many frames the sequence has (in the program's option names).
std::pair<std::size_t, std::size_t> frame_range(const SequenceBuild& request,
                                                const io::KittiSequence& sequence) {
  const std::size_t n = sequence.size();
  const std::string has =
      request.sequence + " has " + std::to_string(n) + " frames (0.." + std::to_string(n - 1) + ")";
  if (request.first >= n)
    throw std::invalid_argument("--first " + std::to_string(request.first) + ": " + has);
  if (request.last && *request.last >= n)
    throw std::invalid_argument("--last " + std::to_string(*request.last) + ": " + has);
  const std::size_t last = request.last ? *request.last : n - 1;
  if (request.first > last)
    throw std::invalid_argument("--first " + std::to_string(request.first) + " is after --last " +
                                std::to_string(last) + " (" + has + ")");
  return {request.first, last};
}

/// Which poses the run uses (metrics.json `poses_source`).
PosesSource poses_source(const SequenceBuild& request, const MappingConfig& config,
                         const io::KittiSequence& sequence) {
  PosesSource source;
  const fs::path sequence_poses = fs::path(request.sequence) / "poses.txt";
  std::error_code error;
  if (request.estimate_poses) {
    source.kind = PosesSource::Kind::registration;
    source.method = config.odometry;
    source.ground_truth = fs::exists(sequence_poses, error);
  } else if (!request.poses.empty()) {
    source.kind = PosesSource::Kind::file;
    source.path = fs::absolute(request.poses).lexically_normal().string();
    source.ground_truth =
        fs::exists(sequence_poses, error) && fs::equivalent(request.poses, sequence_poses, error);
  } else if (sequence.has_poses()) {
    source.kind = PosesSource::Kind::sequence;
    source.path = fs::absolute(sequence_poses).lexically_normal().string();
    source.ground_truth = true;
  } else {
    source.kind = PosesSource::Kind::registration;
    source.method = config.odometry;
  }
  return source;
}

nlohmann::json poses_source_json(const PosesSource& source) {
  const char* kinds[] = {"file", "sequence", "registration"};
  nlohmann::json j = {{"kind", kinds[static_cast<int>(source.kind)]}, {"ground_truth", source.ground_truth}};
  if (source.kind == PosesSource::Kind::registration)
    j["method"] = to_string(source.method);
  else
    j["path"] = source.path;
  return j;
}

}  // namespace

std::string PosesSource::describe() const {
  switch (kind) {
    case Kind::file:
      return "poses: " + path + " (--poses)" +
             (ground_truth ? ": the sequence's own poses.txt, its ground truth; the evaluation compares it "
                             "with itself"
                           : "; the sequence's poses.txt, when it has one, is the ground truth they are "
                             "evaluated against");
    case Kind::sequence:
      return "poses: " + path +
             ", the sequence's ground truth, used as odometry: the map is built on true poses and no "
             "trajectory error is computed (--poses FILE builds on other poses and evaluates them against "
             "it)";
    case Kind::registration:
      return "poses: estimated by " + to_string(method) + " odometry" +
             (ground_truth ? " (--estimate-poses); the sequence's poses.txt is the ground truth they are "
                             "evaluated against"
                           : " (the sequence has no poses.txt; --poses FILE gives poses)");
  }
  return "";
}

SequenceResult build_sequence(const SequenceBuild& request, const SequenceCallbacks& callbacks) {
  const auto say = [&callbacks](const std::string& text) {
    if (callbacks.message) callbacks.message(text);
  };
  const MappingConfig config = !request.config_path.empty() ? load_config(request.config_path)
                               : request.config             ? *request.config
                                                            : MappingConfig();
  if (request.estimate_poses && !request.poses.empty())
    throw std::invalid_argument(
        "--estimate-poses and --poses exclude each other: the poses are either "
        "estimated or read from " +
        request.poses);
  io::SequenceOptions seq_options;
  seq_options.poses_path = request.poses;
  seq_options.without_poses = request.estimate_poses;
  const io::KittiSequence sequence(request.sequence, seq_options);
  for (const auto& note : sequence.notes()) say("note: " + note + "\n");
  // With `poses` or `estimate_poses`, the sequence's own poses.txt (if any) is the ground truth.
  std::optional<io::KittiSequence> truth;
  if ((!request.poses.empty() || request.estimate_poses) &&
      fs::exists(fs::path(request.sequence) / "poses.txt"))
    truth.emplace(request.sequence);
  const PosesSource poses = poses_source(request, config, sequence);
  say(poses.describe() + "\n");
  const auto [first, last] = frame_range(request, sequence);
  const BuildOutputs outputs = output_paths(request.out);
  prepare_output_folder(outputs);
  const FolderBefore before = look_at_folder(outputs.folder, outputs.manifest);

  MapBuilder builder(config, callbacks.frames);
  KittiFrameSource source(sequence, first, last);
  const FrameRun& run = builder.run(source);
  builder.finish();
  const MappingStats& stats = builder.stats();
  if (run.unreadable + run.unobserved + run.out_of_memory > 0) {
    say("skipped " + std::to_string(run.unreadable + run.unobserved + run.out_of_memory) + " of " +
        std::to_string(last - first + 1) + " frames: " + std::to_string(run.unreadable) + " unreadable, " +
        std::to_string(run.unobserved) + " observed too little, " + std::to_string(run.out_of_memory) +
        " too large for memory\n");
  }
  TopoMap& map = builder.map();
  SequenceResult result;
  result.interrupted = run.interrupted;
  if (map.polytopes.empty()) {
    // A map without a single polytope is worth less than the one it would replace.
    if (run.interrupted) {
      say("interrupted before the first polytope: nothing written, the previous outputs in " + request.out +
          " are unchanged\n");
      return result;
    }
    throw std::runtime_error(builder.why_no_polytope(request.sequence) +
                             ". Nothing was written; the previous outputs in " + request.out +
                             " are unchanged");
  }
  if (run.interrupted)
    say("interrupted: writing the map of the " + std::to_string(run.frames.size()) + " frames processed\n");

  map.source = fs::absolute(request.sequence).string();
  map.configuration_yaml = to_yaml(config);
  nlohmann::json metrics =
      run_metrics(map, stats, run, sequence.has_poses() ? nullptr : &builder.odometry_stats(),
                  truth && truth->has_poses() ? &truth->lidar_poses() : nullptr);
  metrics["poses_source"] = poses_source_json(poses);
  metrics["loop_keyframes"] = builder.loops();  // [[old, new], ...]: what `topomap view` draws
  if (truth && truth->has_poses()) {
    const StopRequested stop = [&builder] { return builder.stop_requested(); };
    if (result.interrupted) {
      say("ground-truth evaluation skipped: interrupted\n");
    } else {
      add_trajectory_truth_metrics(metrics, map, run, builder.loops(), truth->lidar_poses());
      if (!add_ground_truth_metrics(metrics, map, *truth, request.sequence, stop)) {
        say("interrupted: ground-truth evaluation stopped; its figures are left out of metrics.json\n");
        result.interrupted = true;
        metrics["interrupted"] = true;
      }
    }
  }
  metrics["peak_rss_mb"] = peak_rss_mb();
  // Everything is computed before anything is written: the outputs appear together or not at all.
  write_outputs(outputs, map, run, sequence.calibration(), metrics, to_commented_yaml(config));
  say(tidy_folder(outputs.folder, before, outputs.names()));
  result.written = true;
  result.map_path = outputs.map;
  result.metrics_json = metrics.dump(2) + "\n";
  result.frames = run.frames.size();
  result.keyframes = map.keyframes.size();
  result.polytopes = map.polytopes.size();
  result.loops = stats.loops_accepted;
  result.edges = map.edges.size();
  result.seconds = run.seconds;
  result.poses_source = poses;
  return result;
}

}  // namespace topomap::mapping
