// The check a floating-point halfspace intersection passes before it is trusted (else: exact fallback).
#include <algorithm>
#include <limits>
#include <utility>

#include "polytope/halfspace_intersection.hpp"

namespace topomap::polytope {

std::string check_intersection(const Planes& planes, const Eigen::Vector3d& interior,
                               const HalfspaceIntersection& result) {
  const auto& vertices = result.vertices;
  if (result.faces.size() < 4 || vertices.size() < 4) return "fewer than four faces or vertices";
  if (result.face_plane.size() != result.faces.size()) return "a face without its plane";
  double reach = 0.0;  // metres: the farthest vertex from the interior point
  for (const Eigen::Vector3d& v : vertices) reach = std::max(reach, (v - interior).norm());
  if (!(reach < kCheckReach_m))
    return "a vertex beyond " + std::to_string(kCheckReach_m) + " m, or not finite";
  double min_depth = std::numeric_limits<double>::infinity();
  for (const Plane& p : planes) min_depth = std::min(min_depth, p.offset - p.n.dot(interior));
  const double tolerance = check_tolerance_m(reach, min_depth);
  // The tolerance at vertex v: the check's plus the vertex's own error bound (ill-conditioned vertices).
  const auto at_vertex = [&](int v) {
    const auto i = static_cast<std::size_t>(v);
    // Capped like the tolerance itself at kCheckPerDepth times the smallest depth: a thin slab's vertices
    // stay held to a fraction of its thickness however ill-conditioned.
    const double room = std::max(0.0, kCheckPerDepth * min_depth - tolerance);
    return i < result.vertex_error_m.size() ? tolerance + std::min(result.vertex_error_m[i], room)
                                            : tolerance;
  };
  thread_local std::vector<std::pair<int, int>> edges;
  edges.clear();
  for (std::size_t f = 0; f < result.faces.size(); ++f) {
    const std::vector<int>& face = result.faces[f];
    if (face.size() < 3) return "a face of fewer than three vertices";
    const Plane& p = planes.at(static_cast<std::size_t>(result.face_plane[f]));
    const double depth = p.offset - p.n.dot(interior);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      if (a < 0 || static_cast<std::size_t>(a) >= vertices.size()) return "a face vertex out of range";
      if (p.n.dot(vertices[static_cast<std::size_t>(a)] - interior) < depth - at_vertex(a))
        return "a face vertex off its plane";
      edges.emplace_back(a, b);
    }
  }
  // A closed convex surface: each directed edge once, with its reverse in the neighbouring face.
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (k > 0 && edges[k] == edges[k - 1]) return "an edge shared by more than two faces";
    const std::pair<int, int> reverse(edges[k].second, edges[k].first);
    if (!std::binary_search(edges.begin(), edges.end(), reverse)) return "an edge on one face only";
  }
  const auto euler = static_cast<long>(vertices.size()) - static_cast<long>(edges.size() / 2) +
                     static_cast<long>(result.faces.size());
  if (euler != 2) return "V - E + F = " + std::to_string(euler) + ", not 2";
  if (!(result.volume_m3 > 0.0)) return "volume " + std::to_string(result.volume_m3) + " m^3, not positive";
  // Locally convex at every edge: the vertex after b in the face across edge a -> b (the face that has b ->
  // a) is inside this face's plane. A closed, connected, locally convex polyhedral surface bounds a convex
  // polytope, on whose edge graph a linear function has no local maximum but the global one.
  thread_local std::vector<std::pair<std::pair<int, int>, int>> after;  // (b, a) -> the vertex after a there
  after.clear();
  for (const std::vector<int>& face : result.faces)
    for (std::size_t k = 0; k < face.size(); ++k)
      after.push_back({{face[k], face[(k + 1) % face.size()]}, face[(k + 2) % face.size()]});
  std::sort(after.begin(), after.end());
  for (std::size_t f = 0; f < result.faces.size(); ++f) {
    const std::vector<int>& face = result.faces[f];
    const Plane& p = planes[static_cast<std::size_t>(result.face_plane[f])];
    const double depth = p.offset - p.n.dot(interior);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::pair<int, int> reverse(face[(k + 1) % face.size()], face[k]);
      const auto it = std::lower_bound(after.begin(), after.end(), std::make_pair(reverse, -1));
      if (it == after.end() || it->first != reverse) return "an edge on one face only";
      if (p.n.dot(vertices[static_cast<std::size_t>(it->second)] - interior) > depth + at_vertex(it->second))
        return "a vertex outside a face's plane";
    }
  }
  // Every other plane: its farthest vertex, found by climbing the edge graph (edges sorted by their first
  // vertex: vertex a's neighbours are first[a] .. first[a + 1]), from the last plane's farthest vertex.
  thread_local std::vector<int> first;
  first.assign(vertices.size() + 1, 0);
  for (const auto& e : edges) ++first[static_cast<std::size_t>(e.first) + 1];
  for (std::size_t a = 1; a < first.size(); ++a) first[a] += first[a - 1];
  int at = 0;
  for (const Plane& p : planes) {
    double height = p.n.dot(vertices[static_cast<std::size_t>(at)] - interior);
    for (bool climbed = true; climbed;) {
      climbed = false;
      for (int k = first[static_cast<std::size_t>(at)]; k < first[static_cast<std::size_t>(at) + 1]; ++k) {
        const int b = edges[static_cast<std::size_t>(k)].second;
        const double h = p.n.dot(vertices[static_cast<std::size_t>(b)] - interior);
        if (h > height) height = h, at = b, climbed = true;
      }
    }
    if (height > p.offset - p.n.dot(interior) + at_vertex(at)) return "a vertex outside a plane";
  }
  return {};
}

}  // namespace topomap::polytope
