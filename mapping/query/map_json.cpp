#include "mapping/query/map_json.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "mapping/geometry/map_geometry_mesh.hpp"
#include "mapping/query/map_json_polytope.hpp"

namespace topomap::mapping {

namespace {

nlohmann::json document_head(const char* document) {
  return {{"schema", kJsonSchemaName}, {"schema_version", kJsonSchemaVersion}, {"document", document}};
}

/// The top 3x4 of T, three rows of four (rotation | translation).
nlohmann::json pose_json(const Eigen::Isometry3d& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}

const MapPolytope& polytope_of(const TopoMap& map, PolytopeId id) {
  if (id >= map.polytopes.size()) {
    const std::size_t n = map.polytopes.size();
    throw std::out_of_range("polytope " + std::to_string(id) + " is not in the map (it has " +
                            std::to_string(n) + " polytopes" +
                            (n > 0 ? ", ids 0.." + std::to_string(n - 1) : std::string()) + ")");
  }
  return map.polytopes[id];
}

std::string number(double v, const char* format = "%.6f") {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string point_text(const nlohmann::json& p) {
  return "(" + number(p[0].get<double>()) + ", " + number(p[1].get<double>()) + ", " +
         number(p[2].get<double>()) + ")";
}

}  // namespace

nlohmann::json vector_json(const Eigen::Vector3d& p) {
  return nlohmann::json::array({p.x(), p.y(), p.z()});
}

std::vector<std::vector<PolytopeId>> neighbour_lists(const TopoMap& map) {
  std::vector<std::vector<PolytopeId>> lists(map.polytopes.size());
  for (const OverlapEdge& e : map.edges) {
    if (e.i < lists.size() && e.j < lists.size()) {
      lists[e.i].push_back(e.j);
      lists[e.j].push_back(e.i);
    }
  }
  for (std::vector<PolytopeId>& list : lists) std::sort(list.begin(), list.end());
  return lists;
}

nlohmann::json polytope_json(const TopoMap& map, const MapPolytope& polytope, PoseSet poses,
                             const std::vector<PolytopeId>& neighbours) {
  const std::string where =
      "polytope " + std::to_string(polytope.id) + " under the " + pose_set_name(poses) + " poses: ";
  // The optimised geometry is the map's own (validated on load); the odometry one is rebuilt from the
  // references, which can fail for a polytope the deformation made valid.
  Eigen::MatrixX3d A = polytope.A_world;
  Eigen::VectorXd b = polytope.b_world;
  if (poses == PoseSet::odometry) {
    try {
      halfspaces_world(map, polytope, poses, A, b);
    } catch (const std::exception& e) {
      throw std::runtime_error(where + e.what());
    }
  }
  const HalfspaceMesh mesh = mesh_of_halfspaces(A, b);
  if (!mesh.ok) throw std::runtime_error(where + mesh.problem);

  nlohmann::json normals = nlohmann::json::array(), offsets = nlohmann::json::array();
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    normals.push_back({A(k, 0), A(k, 1), A(k, 2)});
    offsets.push_back(b(k));
  }
  nlohmann::json vertices = nlohmann::json::array();
  Eigen::Vector3d low = mesh.vertices.front(), high = mesh.vertices.front();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    vertices.push_back(vector_json(v));
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  return {{"id", polytope.id},
          {"anchor_keyframe", polytope.anchor},
          {"halfspaces", {{"normals", normals}, {"offsets", offsets}}},
          {"vertices", vertices},
          {"faces", mesh.faces},
          {"face_halfspaces", mesh.face_plane},
          {"interior", vector_json(mesh.interior)},
          {"depth_m", mesh.depth},
          {"volume_m3", mesh.volume},
          {"aabb_min", vector_json(low)},
          {"aabb_max", vector_json(high)},
          {"neighbours", neighbours}};
}

PoseSet parse_pose_set(const std::string& text, const std::string& option) {
  if (text == "optimised" || text == "optimized") return PoseSet::optimised;
  if (text == "odometry") return PoseSet::odometry;
  throw std::invalid_argument(option + " is '" + text + "'; expected optimised (or optimized) or odometry");
}

const char* pose_set_name(PoseSet poses) {
  return poses == PoseSet::odometry ? "odometry" : "optimised";
}

std::string polytope_document(const TopoMap& map, PolytopeId id, PoseSet poses) {
  const MapPolytope& polytope = polytope_of(map, id);
  nlohmann::json out = document_head("polytope");
  out["poses"] = pose_set_name(poses);
  out["polytope"] = polytope_json(map, polytope, poses, neighbour_lists(map)[id]);
  return out.dump() + "\n";
}

std::string polytope_text(const TopoMap& map, PolytopeId id, PoseSet poses) {
  const MapPolytope& polytope = polytope_of(map, id);
  const nlohmann::json p = polytope_json(map, polytope, poses, neighbour_lists(map)[id]);
  std::string text = "polytope " + std::to_string(id) + " (" + pose_set_name(poses) +
                     " poses), anchor keyframe " + std::to_string(polytope.anchor) + "\n  interior " +
                     point_text(p["interior"]) + ", depth " + number(p["depth_m"].get<double>(), "%.3f") +
                     " m, volume " + number(p["volume_m3"].get<double>(), "%.3f") + " m^3\n  neighbours:";
  for (const auto& n : p["neighbours"]) text += " " + std::to_string(n.get<PolytopeId>());
  if (p["neighbours"].empty()) text += " none";
  const nlohmann::json& h = p["halfspaces"];
  text += "\n  " + std::to_string(h["offsets"].size()) + " halfspaces n.x <= b (world frame, m):\n";
  for (std::size_t k = 0; k < h["offsets"].size(); ++k)
    text += "    n " + point_text(h["normals"][k]) + "  b " + number(h["offsets"][k].get<double>()) + "\n";
  text += "  " + std::to_string(p["vertices"].size()) + " vertices:\n";
  for (const auto& v : p["vertices"]) text += "    " + point_text(v) + "\n";
  return text;
}

std::string map_document(const TopoMap& map) {
  nlohmann::json out = document_head("map");
  out["source"] = map.source;
  out["poses"] = pose_set_name(PoseSet::optimised);
  out["keyframes"] = nlohmann::json::array();
  for (const Keyframe& k : map.keyframes) {
    out["keyframes"].push_back({{"id", k.id},
                                {"frame_index", k.frame_index},
                                {"time_s", k.time},
                                {"T_world_keyframe_odometry", pose_json(k.T_world_keyframe_odometry)},
                                {"T_world_keyframe_optimised", pose_json(k.T_world_keyframe)}});
  }
  const std::vector<std::vector<PolytopeId>> neighbours = neighbour_lists(map);
  out["polytopes"] = nlohmann::json::array();
  for (const MapPolytope& p : map.polytopes)
    out["polytopes"].push_back(polytope_json(map, p, PoseSet::optimised, neighbours[p.id]));
  out["edges"] = nlohmann::json::array();
  for (const OverlapEdge& e : map.edges)
    out["edges"].push_back(
        {{"i", e.i}, {"j", e.j}, {"depth_m", e.depth}, {"point", vector_json(e.point_world)}});
  return out.dump() + "\n";
}

}  // namespace topomap::mapping
