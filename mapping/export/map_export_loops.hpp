#pragma once
/// \file
/// The build's loop closures, for the pictures of a map (`topomap export` top view, `topomap view`). The
/// map file stores no loop records: `topomap build` writes them to metrics.json beside the map, as
/// `loop_keyframes` ([[old keyframe, new keyframe], ...]). This reads them, once, for every view.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

using LoopPairs = std::vector<std::pair<KeyframeId, KeyframeId>>;

struct LoopRecords {
  /// Accepted loop closures as (old keyframe, new keyframe); unset when they are unknown.
  std::optional<LoopPairs> loops;
  std::string source;   ///< the metrics.json they came from, or why they are unknown
  std::string warning;  ///< non-empty: a metrics.json beside the map was passed over, and why
};

/// Reads `metrics_path` (given by the user as `option`), or without it the metrics.json beside
/// `map_path` when there is one. A metrics.json whose `keyframes` or `polytopes` count differs from `map`
/// belongs to another build: an error when given, passed over with a warning when found beside the map.
/// Throws io::IoError naming the file and the JSON pointer for a file that is not JSON, a malformed pair,
/// or a keyframe id the map does not have; io::require_regular_file's error for a folder or FIFO.
LoopRecords read_loop_records(const std::string& map_path, const std::string& metrics_path,
                              const TopoMap& map, const std::string& option = "--metrics");

}  // namespace topomap::mapping
