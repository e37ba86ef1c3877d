#pragma once
/// \file
/// `topomap build` as one call: open a KITTI-format sequence, check the output folder, run every frame
/// through a MapBuilder, and write the map, the trajectories (odometry and optimised, KITTI and TUM),
/// config.yaml, metrics.json (with the ground-truth figures when the sequence has them) and manifest.json
/// as one atomic group; files of an earlier build are replaced, others left
/// (mapping/pipeline/build_folder.hpp). The program and the Python module `topomap.build` are thin layers
/// over it.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "mapping/config/config.hpp"
#include "mapping/pipeline/map_builder.hpp"

namespace topomap::mapping {

/// What to build and where.
struct SequenceBuild {
  std::string sequence;  ///< KITTI-format folder (velodyne/, poses.txt, calib.txt, times.txt)
  std::string out;       ///< output folder (created)
  std::string poses;     ///< KITTI poses file to use as odometry; the folder's poses.txt is then the truth
  /// Estimate the poses by registration (MappingConfig::odometry) even when the folder has poses.txt, which
  /// is then the ground truth they are evaluated against. Not with `poses`.
  bool estimate_poses = false;
  std::string config_path;  ///< YAML configuration; empty: `config` (or the defaults)
  std::optional<MappingConfig> config;
  std::size_t first = 0;            ///< first frame, position in the sequence
  std::optional<std::size_t> last;  ///< last frame, inclusive; default the sequence's last
};

/// The callbacks of the frame loop, plus `message`: the text `topomap build` prints on standard error
/// (notes, the summary of skipped frames, interruptions), lines ending in '\n'. May be empty.
struct SequenceCallbacks {
  BuildCallbacks frames;
  std::function<void(const std::string&)> message;
};

/// Which poses placed the keyframes (metrics.json `poses_source`, docs/formats.md).
struct PosesSource {
  enum class Kind { file, sequence, registration };
  Kind kind = Kind::registration;
  std::string path;                             ///< file and sequence: the poses file, absolute
  OdometryMethod method = OdometryMethod::icp;  ///< registration: the odometry that estimated them
  /// The poses are the sequence's poses.txt, the file the evaluation takes as ground truth (`sequence`,
  /// or `--poses` naming that very file): the map is then built on true poses.
  bool ground_truth = false;
  /// One line for the console: "poses: ... (why)".
  std::string describe() const;
};

/// What was done.
struct SequenceResult {
  bool written = false;      ///< false only when stopped before the first polytope: nothing written
  bool interrupted = false;  ///< stopped (frames left, or during the ground-truth evaluation)
  std::string map_path;      ///< OUT/map.topomap
  std::string metrics_json;  ///< the content of metrics.json (docs/formats.md), empty when not written
  std::size_t frames = 0, keyframes = 0, polytopes = 0, loops = 0, edges = 0;
  double seconds = 0.0;  ///< wall time of the frame loop
  PosesSource poses_source;
};

/// Throws io::IoError for an unreadable sequence or configuration (naming file and line),
/// std::invalid_argument for a frame range or an output folder that cannot be used (before any frame is
/// read), std::runtime_error when no polytope was made (counts and the first reason; nothing written, the
/// previous outputs unchanged), io::IoError naming the file when an output cannot be written.
SequenceResult build_sequence(const SequenceBuild& request, const SequenceCallbacks& callbacks = {});

}  // namespace topomap::mapping
