#include "mapping/query/map_query_corridor.hpp"

#include <cstdio>

#include "mapping/geometry/map_geometry_mesh.hpp"
#include "mapping/query/map_json_polytope.hpp"
#include "polytope/deepest_point.hpp"

namespace topomap::mapping {

nlohmann::json corridor_polytope_json(const CorridorPolytope& p) {
  nlohmann::json rows = nlohmann::json::array(), vertices = nlohmann::json::array();
  for (Eigen::Index k = 0; k < p.A.rows(); ++k) rows.push_back({p.A(k, 0), p.A(k, 1), p.A(k, 2), p.b(k)});
  for (const Eigen::Vector3d& v : p.vertices) vertices.push_back(vector_json(v));
  nlohmann::json next = nullptr;
  if (p.overlap_with_next)
    next = {{"point", vector_json(p.overlap_with_next->first)}, {"depth_m", p.overlap_with_next->second}};
  return {{"halfspaces", rows},
          {"vertices", vertices},
          {"faces", p.faces},
          {"seed", vector_json(p.seed)},
          {"interior", vector_json(p.interior)},
          {"depth_m", p.depth_m},
          {"volume_m3", p.volume_m3},
          {"overlap_with_next", next}};
}

std::string report_corridor(const MapIndex& index, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                            bool json) {
  const TopoMap& map = index.map();
  const FreePath path = index.path(from, to);
  std::vector<CorridorPolytope> chain;
  polytope::DeepestPointLp lp;
  for (std::size_t k = 0; k < path.polytopes.size(); ++k) {
    const MapPolytope& m = map.polytopes[path.polytopes[k]];
    CorridorPolytope c;
    c.A = m.A_world;
    c.b = m.b_world;
    const HalfspaceMesh mesh = mesh_of_halfspaces(m.A_world, m.b_world);
    c.vertices = mesh.ok ? mesh.vertices : m.vertices_world;
    c.faces = mesh.faces;
    c.seed = path.waypoints[k];  // segment k starts here, inside polytope k
    c.interior = m.interior_world;
    c.depth_m = m.interior_depth;
    c.volume_m3 = m.volume_m3;
    if (k + 1 < path.polytopes.size()) {
      const MapPolytope& n = map.polytopes[path.polytopes[k + 1]];
      const polytope::DeepestPoint d = lp.solve(m.A_world, m.b_world, n.A_world, n.b_world);
      c.overlap_with_next = std::make_pair(d.point, d.depth);
    }
    chain.push_back(std::move(c));
  }
  if (json) {
    nlohmann::json out = {{"schema", kCorridorSchemaName}, {"schema_version", kCorridorSchemaVersion},
                          {"document", "corridor"},        {"from", vector_json(from)},
                          {"to", vector_json(to)},         {"found", path.found}};
    if (!path.found) out["reason"] = path.reason;
    out["waypoints"] = nlohmann::json::array();
    for (const Eigen::Vector3d& w : path.waypoints) out["waypoints"].push_back(vector_json(w));
    out["length_m"] = path.length_m;
    out["polytope_ids"] = path.polytopes;
    out["polytopes"] = nlohmann::json::array();
    for (const CorridorPolytope& c : chain) out["polytopes"].push_back(corridor_polytope_json(c));
    return out.dump() + "\n";
  }
  char line[200];
  if (!path.found) {
    std::snprintf(line, sizeof line, "no corridor from (%.3f, %.3f, %.3f) to (%.3f, %.3f, %.3f): ", from.x(),
                  from.y(), from.z(), to.x(), to.y(), to.z());
    return line + path.reason + "\n";
  }
  std::snprintf(line, sizeof line, "corridor of %zu polytopes along %.3f m\n", chain.size(), path.length_m);
  std::string text = line;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    std::snprintf(line, sizeof line, "  polytope %u: %ld halfspaces, %.3f m^3", path.polytopes[k],
                  static_cast<long>(chain[k].A.rows()), chain[k].volume_m3);
    text += line;
    if (chain[k].overlap_with_next) {
      const auto& [p, d] = *chain[k].overlap_with_next;
      std::snprintf(line, sizeof line, "; overlap with the next at (%.3f, %.3f, %.3f), depth %.3f m", p.x(),
                    p.y(), p.z(), d);
      text += line;
    }
    text += "\n";
  }
  return text;
}

}  // namespace topomap::mapping
