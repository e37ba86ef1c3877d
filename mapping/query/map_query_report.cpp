#include "mapping/query/map_query_report.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mapping/geometry/union_volume.hpp"
#include "mapping/query/map_json.hpp"
#include "mapping/query/map_json_polytope.hpp"
#include "mapping/query/map_summary.hpp"

namespace topomap::mapping {

namespace {

nlohmann::json point_json(const Eigen::Vector3d& p) {
  return vector_json(p);
}

std::string point_text(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return text;
}

std::string metres(double v) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

std::string ids_text(const std::vector<PolytopeId>& ids, const char* separator) {
  std::string text;
  for (std::size_t k = 0; k < ids.size(); ++k) text += (k ? separator : "") + std::to_string(ids[k]);
  return text;
}

void add_path(nlohmann::json& out, const FreePath& path) {
  out["waypoints"] = nlohmann::json::array();
  for (const Eigen::Vector3d& w : path.waypoints) out["waypoints"].push_back(point_json(w));
  out["polytopes"] = path.polytopes;
  out["length_m"] = path.length_m;
  if (!path.found) out["reason"] = path.reason;
}

/// What a corridor-based trajectory optimiser needs beside the waypoints: `corridor`, the polytope object
/// of every segment (halfspaces, vertices, ...), and `overlaps`, for each consecutive pair of segments a
/// point inside both polytopes (the waypoint between them) with its depth in both (metres).
void add_corridor(nlohmann::json& out, const TopoMap& map, const FreePath& path) {
  const std::vector<std::vector<PolytopeId>> neighbours = neighbour_lists(map);
  out["corridor"] = nlohmann::json::array();
  for (const PolytopeId k : path.polytopes)
    out["corridor"].push_back(polytope_json(map, map.polytopes[k], PoseSet::optimised, neighbours[k]));
  out["overlaps"] = nlohmann::json::array();
  for (std::size_t k = 0; k + 1 < path.polytopes.size(); ++k) {
    const MapPolytope &a = map.polytopes[path.polytopes[k]], &b = map.polytopes[path.polytopes[k + 1]];
    const Eigen::Vector3d& x = path.waypoints[k + 1];
    const double depth =
        std::min((a.b_world - a.A_world * x).minCoeff(), (b.b_world - b.A_world * x).minCoeff());
    out["overlaps"].push_back({{"polytopes", {a.id, b.id}}, {"point", point_json(x)}, {"depth_m", depth}});
  }
}

std::string waypoints_text(const FreePath& path) {
  std::string text;
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    text += "  " + point_text(path.waypoints[k]);
    if (k < path.polytopes.size()) text += "  -- in polytope " + std::to_string(path.polytopes[k]) + " -->";
    text += "\n";
  }
  return text;
}

std::string unknown_text(const MapIndex& index, std::int64_t id) {
  const std::size_t n = index.map().polytopes.size();
  return "polytope " + std::to_string(id) + " is not in the map (it has " + std::to_string(n) + " polytopes" +
         (n > 0 ? ", ids 0.." + std::to_string(n - 1) : std::string()) + ")";
}

}  // namespace

std::string report_info(const MapIndex& index, bool json) {
  const TopoMap& map = index.map();
  double total = 0.0;
  for (const MapPolytope& p : map.polytopes) total += p.volume_m3;
  const double mean = map.polytopes.empty() ? 0.0 : total / static_cast<double>(map.polytopes.size());
  const UnionVolume free_space = union_volume(map.polytopes);
  const MapSummary summary = summarise(map);
  if (!json) {
    return "source: " + map.source + "\nkeyframes " + std::to_string(map.keyframes.size()) + " (frames " +
           std::to_string(summary.first_frame) + ".." + std::to_string(summary.last_frame) + ", " +
           metres(summary.duration_s) + " s), polytopes " + std::to_string(map.polytopes.size()) +
           ", edges " + std::to_string(map.edges.size()) + ", connected components " +
           std::to_string(index.components()) + "\ntrajectory: " + metres(summary.trajectory_length_m) +
           " m between keyframes (optimised poses)\nextent: " + point_text(summary.extent_min) + " .. " +
           point_text(summary.extent_max) + " m (world frame)\nvolume: union " +
           metres(free_space.volume_m3) + " m^3 (overlaps counted once), sum " + metres(total) +
           " m^3, mean " + metres(mean) + " m^3\nbuilt with: " + configuration_text(summary.configuration) +
           "\n";
  }
  nlohmann::json out = {{"source", map.source},
                        {"keyframes", map.keyframes.size()},
                        {"polytopes", map.polytopes.size()},
                        {"edges", map.edges.size()},
                        {"connected_components", index.components()},
                        {"first_frame", summary.first_frame},
                        {"last_frame", summary.last_frame},
                        {"duration_s", summary.duration_s},
                        {"trajectory_length_m", summary.trajectory_length_m},
                        {"extent_min", point_json(summary.extent_min)},
                        {"extent_max", point_json(summary.extent_max)},
                        {"configuration", summary.configuration},
                        {"total_volume_m3", total},
                        {"union_volume_m3", free_space.volume_m3},
                        {"overlapping_pairs", free_space.overlapping_pairs},
                        {"mean_volume_m3", mean},
                        {"polytope_list", nlohmann::json::array()}};
  for (const MapPolytope& p : map.polytopes) {
    out["polytope_list"].push_back({{"id", p.id},
                                    {"keyframe", p.anchor},
                                    {"volume", p.volume_m3},
                                    {"interior", point_json(p.interior_world)}});
  }
  return out.dump() + "\n";
}

std::string report_contains(const MapIndex& index, const Eigen::Vector3d& x, bool json) {
  const std::vector<PolytopeId> inside = index.containing(x);
  if (json) {
    return nlohmann::json({{"point", point_json(x)}, {"inside", !inside.empty()}, {"polytopes", inside}})
               .dump() +
           "\n";
  }
  if (inside.empty()) return "point " + point_text(x) + " is outside every polytope\n";
  return "point " + point_text(x) + " is inside " + std::to_string(inside.size()) +
         (inside.size() == 1 ? " polytope: " : " polytopes: ") + ids_text(inside, " ") + "\n";
}

std::string report_connected(const MapIndex& index, std::int64_t i, std::int64_t j, bool json) {
  nlohmann::json out = {{"i", i}, {"j", j}};
  FreePath path;
  std::string unknown;
  if (!index.known(i)) unknown = unknown_text(index, i);
  if (unknown.empty() && !index.known(j)) unknown = unknown_text(index, j);
  if (unknown.empty()) {
    path = index.path_between(static_cast<PolytopeId>(i), static_cast<PolytopeId>(j));
  } else {
    path.reason = unknown;
  }
  if (json) {
    out["known"] = unknown.empty();
    out["connected"] = path.found;
    add_path(out, path);
    return out.dump() + "\n";
  }
  const std::string pair = "polytopes " + std::to_string(i) + " and " + std::to_string(j);
  if (!unknown.empty()) return unknown + "\n";
  if (!path.found) return pair + " are not connected: " + path.reason + "\n";
  return pair + " are connected: " + ids_text(path.polytopes, " -> ") + " (" + metres(path.length_m) +
         " m between their interior points)\n" + waypoints_text(path);
}

std::string report_path(const MapIndex& index, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                        bool json) {
  const FreePath path = index.path(from, to);
  if (json) {
    nlohmann::json out = {{"schema", kJsonSchemaName}, {"schema_version", kJsonSchemaVersion},
                          {"document", "path"},        {"poses", pose_set_name(PoseSet::optimised)},
                          {"from", point_json(from)},  {"to", point_json(to)},
                          {"found", path.found}};
    add_path(out, path);
    add_corridor(out, index.map(), path);
    return out.dump() + "\n";
  }
  if (!path.found)
    return "no path from " + point_text(from) + " to " + point_text(to) + ": " + path.reason + "\n";
  return "path of " + metres(path.length_m) + " m through " + std::to_string(path.polytopes.size()) +
         " segments, polytopes " + ids_text(path.polytopes, " -> ") + "\n" + waypoints_text(path);
}

}  // namespace topomap::mapping
