#include "mapping/export/map_export_loops.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/error.hpp"

namespace topomap::mapping {

namespace fs = std::filesystem;
using io::IoError;

LoopRecords read_loop_records(const std::string& map_path, const std::string& metrics_path,
                              const TopoMap& map, const std::string& option) {
  LoopRecords out;
  const bool given = !metrics_path.empty();
  const std::string file =
      given ? metrics_path : (fs::path(map_path).parent_path() / "metrics.json").string();
  if (!given && !fs::exists(file)) {
    out.source = "no metrics.json beside the map: loop closures unknown";
    return out;
  }
  io::require_regular_file(file, given ? option : "metrics.json beside the map");
  std::ifstream in(file, std::ios::binary);
  nlohmann::json metrics;
  try {
    in >> metrics;
  } catch (const nlohmann::json::exception& e) {
    throw IoError(file, std::string("is not JSON: ") + e.what());
  }
  if (!metrics.is_object()) throw IoError(file, "expected a JSON object (metrics.json of topomap build)");
  for (const auto& [key, count] : {std::pair<const char*, std::size_t>{"keyframes", map.keyframes.size()},
                                   {"polytopes", map.polytopes.size()}}) {
    if (metrics.contains(key) && metrics[key] != count) {
      const std::string why = "/" + std::string(key) + " is " + metrics[key].dump() + " but the map " +
                              map_path + " has " + std::to_string(count) + ": not the metrics of this map";
      if (given) throw IoError(file, why);
      out.warning = file + ": " + why + "; loop closures not shown";
      out.source = file + " belongs to another build: loop closures unknown";
      return out;
    }
  }
  if (!metrics.contains("loop_keyframes")) {
    out.source = file + " has no loop_keyframes (an older build): loop closures unknown";
    return out;
  }
  const nlohmann::json& loops = metrics["loop_keyframes"];
  if (!loops.is_array()) throw IoError(file, "/loop_keyframes: expected an array of [old, new] keyframe ids");
  LoopPairs pairs;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const nlohmann::json& pair = loops[k];
    const std::string where = "/loop_keyframes/" + std::to_string(k);
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_unsigned() ||
        !pair[1].is_number_unsigned())
      throw IoError(file, where + ": expected [old keyframe, new keyframe], found " + pair.dump());
    for (const nlohmann::json& id : pair) {
      if (id.get<std::uint64_t>() >= map.keyframes.size()) {
        throw IoError(file, where + ": keyframe " + id.dump() + " is not in the map " + map_path +
                                " (it has " + std::to_string(map.keyframes.size()) + " keyframes)");
      }
    }
    pairs.emplace_back(pair[0].get<KeyframeId>(), pair[1].get<KeyframeId>());
  }
  out.loops = std::move(pairs);
  out.source = file;
  return out;
}

}  // namespace topomap::mapping
