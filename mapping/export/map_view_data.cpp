#include "mapping/export/map_view_data.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mapping/geometry/map_geometry.hpp"
#include "mapping/query/map_json.hpp"
#include "mapping/query/map_json_polytope.hpp"
#include "mapping/query/map_query.hpp"

namespace topomap::mapping {

namespace {

using nlohmann::json;

double rounded(double v) {
  return std::round(v / kViewCoordinateStep) * kViewCoordinateStep;
}

void append_point(json& flat, const Eigen::Vector3d& p) {
  for (int k = 0; k < 3; ++k) flat.push_back(rounded(p(k)));
}

/// [x, y, z, qx, qy, qz, qw]: position (m) and orientation (unit quaternion) of T.
json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d t = T.translation();
  return {rounded(t.x()), rounded(t.y()), rounded(t.z()), q.x(), q.y(), q.z(), q.w()};
}

/// The polytope for the viewer: the optimised mesh of its JSON object (`v`, `faces`), and `vo`, the same
/// vertices before optimisation. `vo` is the odometry mesh when rebuilding under the odometry poses gives
/// the same faces (so vertex k of one is vertex k of the other and the viewer can interpolate); otherwise
/// the optimised mesh moved rigidly with its anchor keyframe (`odometry_exact` false).
json polytope_view(const TopoMap& map, const MapPolytope& p, const std::vector<PolytopeId>& neighbours,
                   ViewStats& stats) {
  const json after = polytope_json(map, p, PoseSet::optimised, neighbours);
  std::vector<Eigen::Vector3d> vertices;
  for (const json& v : after["vertices"]) vertices.emplace_back(v[0], v[1], v[2]);
  std::vector<Eigen::Vector3d> before;
  try {
    const json odometry = polytope_json(map, p, PoseSet::odometry, neighbours);
    if (odometry["faces"] == after["faces"] && odometry["vertices"].size() == vertices.size()) {
      for (const json& v : odometry["vertices"]) before.emplace_back(v[0], v[1], v[2]);
    }
  } catch (const std::runtime_error&) {
    // Not a polytope under the odometry poses: shown moved with its anchor instead (below).
  }
  const bool exact = !before.empty();
  if (!exact) {
    const Keyframe& anchor = map.keyframes.at(p.anchor);
    const Eigen::Isometry3d T_before_after =
        anchor.T_world_keyframe_odometry * anchor.T_world_keyframe.inverse();
    for (const Eigen::Vector3d& v : vertices) before.push_back(T_before_after * v);
    ++stats.odometry_rigid;
  }
  json v = json::array(), vo = json::array();
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    append_point(v, vertices[k]);
    append_point(vo, before[k]);
  }
  return {{"id", p.id},
          {"anchor_keyframe", p.anchor},
          {"volume_m3", after["volume_m3"]},
          {"depth_m", after["depth_m"]},
          {"interior", after["interior"]},
          {"neighbours", neighbours},
          {"faces", after["faces"]},
          {"v", v},
          {"vo", vo},
          {"odometry_exact", exact}};
}

/// Every keyframe's points in its own frame, one in every `stride` over the whole map (flat x, y, z).
json points_view(const TopoMap& map, std::size_t max_points, ViewStats& stats) {
  std::size_t total = 0;
  for (const Keyframe& k : map.keyframes) total += k.points_local.size();
  json out = json::array();
  if (max_points == 0 || total == 0) return out;
  const std::size_t stride = (total + max_points - 1) / max_points;
  std::size_t index = 0;
  for (const Keyframe& k : map.keyframes) {
    json flat = json::array();
    for (const Eigen::Vector3d& p : k.points_local) {
      if (index++ % stride == 0) append_point(flat, p);
    }
    stats.points += flat.size() / 3;
    out.push_back({{"keyframe", k.id}, {"local", flat}});
  }
  return out;
}

json path_view(const MapIndex& index, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
               ViewStats& stats) {
  const FreePath path = index.path(from, to);
  json waypoints = json::array();
  for (const Eigen::Vector3d& w : path.waypoints) append_point(waypoints, w);
  stats.path_found = path.found;
  std::string chain;
  for (const PolytopeId id : path.polytopes) chain += (chain.empty() ? "" : " ") + std::to_string(id);
  stats.path_text = path.found ? std::to_string(path.length_m) + " m through polytopes " + chain
                               : "no path: " + path.reason;
  return {{"from", vector_json(from)}, {"to", vector_json(to)},  {"found", path.found},
          {"reason", path.reason},     {"waypoints", waypoints}, {"polytopes", path.polytopes},
          {"length_m", path.length_m}};
}

}  // namespace

std::string view_data_json(const TopoMap& map, const ViewRequest& request, ViewStats& stats) {
  stats = ViewStats{};
  json out = {{"schema", "topomap-view"}, {"schema_version", 1}};
  out["map_file"] = request.map_file;
  out["source"] = map.source;
  out["configuration_yaml"] = map.configuration_yaml;
  out["initial_poses"] = request.poses;
  out["keyframes"] = json::array();
  double largest_correction = 0.0;  // metres
  for (const Keyframe& k : map.keyframes) {
    out["keyframes"].push_back({{"id", k.id},
                                {"frame_index", k.frame_index},
                                {"time_s", k.time},
                                {"odometry", pose_json(k.T_world_keyframe_odometry)},
                                {"optimised", pose_json(k.T_world_keyframe)}});
    largest_correction =
        std::max(largest_correction,
                 (k.T_world_keyframe.translation() - k.T_world_keyframe_odometry.translation()).norm());
  }
  const std::vector<std::vector<PolytopeId>> neighbours = neighbour_lists(map);
  out["polytopes"] = json::array();
  double volume = 0.0;
  for (const MapPolytope& p : map.polytopes) {
    out["polytopes"].push_back(polytope_view(map, p, neighbours[p.id], stats));
    volume += p.volume_m3;
  }
  stats.polytopes = map.polytopes.size();
  out["edges"] = json::array();
  for (const OverlapEdge& e : map.edges) out["edges"].push_back({e.i, e.j});
  out["loops_source"] = request.loops_source;
  if (request.loops) {
    out["loops"] = json::array();
    for (const auto& [old_keyframe, new_keyframe] : *request.loops) {
      if (old_keyframe >= map.keyframes.size() || new_keyframe >= map.keyframes.size()) {
        throw std::invalid_argument(request.loops_source + ": loop closure " + std::to_string(old_keyframe) +
                                    " - " + std::to_string(new_keyframe) +
                                    " names a keyframe that is not in " + "the map (it has " +
                                    std::to_string(map.keyframes.size()) + " keyframes)");
      }
      out["loops"].push_back({old_keyframe, new_keyframe});
    }
  } else {
    out["loops"] = nullptr;
  }
  out["points"] = points_view(map, request.max_points, stats);
  const MapIndex index(map);
  out["path"] = request.path ? path_view(index, request.path->first, request.path->second, stats) : json();
  out["summary"] = {{"keyframes", map.keyframes.size()},
                    {"polytopes", map.polytopes.size()},
                    {"edges", map.edges.size()},
                    {"components", index.components()},
                    {"total_volume_m3", volume},
                    {"largest_correction_m", largest_correction},
                    {"poses_differ", poses_differ(map)},
                    {"odometry_rigid", stats.odometry_rigid},
                    {"points", stats.points}};
  return out.dump();
}

}  // namespace topomap::mapping
