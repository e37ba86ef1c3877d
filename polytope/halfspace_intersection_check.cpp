// The check a floating-point halfspace intersection passes before it is trusted (else: exact fallback).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "polytope/halfspace_intersection.hpp"

namespace topomap::polytope {

namespace {

/// Cells of the unit sphere for ordering normals, without trigonometry: the cube face of the normal's
/// largest component (6), then a kCells x kCells grid on that face, rows walked alternately left and right
/// so that consecutive cells are neighbours.
constexpr int kCells = 8;
/// Up to this many (vertex, plane) pairs the check tests every vertex against every plane in scope instead of
/// the steepest ascent (about 10 ns a pair: 1 ms at the limit; a KITTI polytope has a few thousand pairs,
/// the 1000-plane cylinders of the build tests 10^6 and keep the ascent).
constexpr std::size_t kBruteForcePairs = 100000;

int normal_cell(const Eigen::Vector3d& n) {
  int axis = 0;
  n.cwiseAbs().maxCoeff(&axis);
  const double top = std::abs(n[axis]);
  if (!(top > 0.0)) return 0;
  const auto grid = [](double t) {  // t in [-1, 1]
    return std::max(0, std::min(kCells - 1, static_cast<int>((t + 1.0) * 0.5 * kCells)));
  };
  const int row = grid(n[(axis + 1) % 3] / top);
  int column = grid(n[(axis + 2) % 3] / top);
  if (row % 2 == 1) column = kCells - 1 - column;
  const int face = 2 * axis + (n[axis] < 0.0 ? 1 : 0);
  return (face * kCells + row) * kCells + column;
}

}  // namespace

std::string check_intersection(const Planes& planes, const Eigen::Vector3d& interior,
                               const HalfspaceIntersection& result, CheckScope scope) {
  const std::size_t n_vertices = result.vertices.size();
  if (result.faces.size() < 4 || n_vertices < 4) return "fewer than four faces or vertices";
  if (result.face_plane.size() != result.faces.size()) return "a face without its plane";
  // Compact copies in the interior point's frame: vertex positions, and each plane as (normal, depth).
  thread_local std::vector<Eigen::Vector3d> local;
  thread_local std::vector<Eigen::Vector4d> plane_depth;
  local.resize(n_vertices);
  plane_depth.resize(planes.size());
  double reach = 0.0;  // metres: the farthest vertex from the interior point
  for (std::size_t v = 0; v < n_vertices; ++v) {
    local[v] = result.vertices[v] - interior;
    reach = std::max(reach, local[v].norm());
  }
  if (!(reach < kCheckReach_m))
    return "a vertex beyond " + std::to_string(kCheckReach_m) + " m, or not finite";
  double min_depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const double depth = planes[i].offset - planes[i].n.dot(interior);
    plane_depth[i] << planes[i].n, depth;
    min_depth = std::min(min_depth, depth);
  }
  const double tolerance = check_tolerance_m(reach, min_depth);
  // The allowance at each vertex: the check's tolerance plus the vertex's own error bound (ill-conditioned
  // vertices), capped like the tolerance at kCheckPerDepth times the smallest depth, so that a thin slab's
  // vertices stay held to a fraction of its thickness however ill-conditioned.
  thread_local std::vector<double> allowance;
  allowance.assign(n_vertices, tolerance);
  const double room = std::max(0.0, kCheckPerDepth * min_depth - tolerance);
  for (std::size_t v = 0; v < std::min(n_vertices, result.vertex_error_m.size()); ++v)
    allowance[v] += std::min(result.vertex_error_m[v], room);
  const auto height = [&](std::size_t plane, int v) {  // metres above the plane (> 0: outside)
    const Eigen::Vector4d& p = plane_depth[plane];
    return p.head<3>().dot(local[static_cast<std::size_t>(v)]) - p[3];
  };

  // Every directed face edge a -> b, grouped by a (a counting sort: vertex a's edges are
  // out[first[a]] .. out[first[a + 1]]), with the vertex after b in its face. Each face vertex on its plane.
  struct HalfEdge {
    int to, after;
  };
  thread_local std::vector<int> first, fill;
  thread_local std::vector<HalfEdge> out;
  first.assign(n_vertices + 1, 0);
  std::size_t n_edges = 0;
  for (std::size_t f = 0; f < result.faces.size(); ++f) {
    const std::vector<int>& face = result.faces[f];
    if (face.size() < 3) return "a face of fewer than three vertices";
    const auto plane = static_cast<std::size_t>(result.face_plane[f]);
    if (plane >= planes.size()) return "a face's plane out of range";
    for (const int a : face) {
      if (a < 0 || static_cast<std::size_t>(a) >= n_vertices) return "a face vertex out of range";
      if (height(plane, a) < -allowance[static_cast<std::size_t>(a)]) return "a face vertex off its plane";
      ++first[static_cast<std::size_t>(a) + 1];
    }
    n_edges += face.size();
  }
  for (std::size_t a = 1; a < first.size(); ++a) first[a] += first[a - 1];
  fill.assign(first.begin(), first.end() - 1);
  out.resize(n_edges);
  for (const std::vector<int>& face : result.faces)
    for (std::size_t k = 0; k < face.size(); ++k)
      out[static_cast<std::size_t>(fill[static_cast<std::size_t>(face[k])]++)] = {
          face[(k + 1) % face.size()], face[(k + 2) % face.size()]};

  // A closed surface: each directed edge once, with its reverse in the neighbouring face; and locally
  // convex at every edge: the vertex after a in the face across edge a -> b (the face that has b -> a) is
  // inside this face's plane.
  for (std::size_t a = 0; a < n_vertices; ++a)
    for (int k = first[a]; k < first[a + 1]; ++k)
      for (int m = k + 1; m < first[a + 1]; ++m)
        if (out[static_cast<std::size_t>(k)].to == out[static_cast<std::size_t>(m)].to)
          return "an edge shared by more than two faces";
  for (std::size_t f = 0; f < result.faces.size(); ++f) {
    const std::vector<int>& face = result.faces[f];
    const auto plane = static_cast<std::size_t>(result.face_plane[f]);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      int across = -1;
      for (int e = first[static_cast<std::size_t>(b)]; e < first[static_cast<std::size_t>(b) + 1]; ++e)
        if (out[static_cast<std::size_t>(e)].to == a) across = out[static_cast<std::size_t>(e)].after;
      if (across < 0) return "an edge on one face only";
      if (height(plane, across) > allowance[static_cast<std::size_t>(across)])
        return "a vertex outside a face's plane";
    }
  }
  const auto euler =
      static_cast<long>(n_vertices) - static_cast<long>(n_edges / 2) + static_cast<long>(result.faces.size());
  if (euler != 2) return "V - E + F = " + std::to_string(euler) + ", not 2";
  if (!(result.volume_m3 > 0.0)) return "volume " + std::to_string(result.volume_m3) + " m^3, not positive";

  // Every plane in scope: no vertex above it. Beyond kBruteForcePairs, each plane's farthest vertex is found
  // by steepest ascent on the edge graph (a closed, connected, locally convex polyhedral surface bounds a
  // convex polytope, on whose edge graph a linear function has no local maximum but the global one). A face's
  // plane climbs from its own face; the others in the order of their normals' cells on the unit sphere, each
  // from the previous one's top, near its own.
  thread_local std::vector<int> face_of;  // per plane, its face or -1
  face_of.assign(planes.size(), -1);
  for (std::size_t f = 0; f < result.faces.size(); ++f)
    face_of[static_cast<std::size_t>(result.face_plane[f])] = static_cast<int>(f);
  thread_local std::vector<std::pair<int, int>> by_cell;  // (cell of the normal, plane); faces first (-1)
  by_cell.clear();
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (face_of[i] >= 0) {
      by_cell.emplace_back(-1, static_cast<int>(i));
    } else if (scope == CheckScope::kEveryPlane || planes[i].source.kind == PlaneSource::Kind::box) {
      by_cell.emplace_back(normal_cell(planes[i].n), static_cast<int>(i));
    }
  }
  // A plane dropped as a duplicate of a face's (within kDuplicatePlaneTolerance in normal and depth) may
  // be crossed by that much per metre of the vertex's L1 distance from the interior point, plus once;
  // capped like every allowance at kCheckPerDepth times the smallest depth (thin slabs stay tight).
  const auto slack = [&](std::size_t v) {
    const double duplicate = std::min(std::max(0.0, kCheckPerDepth * min_depth - allowance[v]),
                                      kDuplicatePlaneTolerance * (1.0 + local[v].lpNorm<1>()));
    return allowance[v] + duplicate;
  };
  // The ascent below relies on the surface being convex, which the local tests above did not prove in soak
  // seed 81866 (a flat cloud 1e6 m away: they passed, and a vertex lay 0.3 m outside four face planes that
  // the ascent never reached). Where it is affordable, every vertex meets every plane in scope instead.
  if (n_vertices * by_cell.size() <= kBruteForcePairs) {
    thread_local std::vector<double> vertex_slack;
    vertex_slack.resize(n_vertices);
    for (std::size_t v = 0; v < n_vertices; ++v) vertex_slack[v] = slack(v);
    for (const auto& cell_plane : by_cell) {
      const Eigen::Vector4d& p = plane_depth[static_cast<std::size_t>(cell_plane.second)];
      for (std::size_t v = 0; v < n_vertices; ++v)
        if (p.head<3>().dot(local[v]) - p[3] > vertex_slack[v]) return "a vertex outside a plane";
    }
    return {};
  }
  std::sort(by_cell.begin(), by_cell.end());
  int at = result.faces[0][0];  // a vertex on the surface
  for (const auto& cell_plane : by_cell) {
    const auto plane = static_cast<std::size_t>(cell_plane.second);
    if (face_of[plane] >= 0) at = result.faces[static_cast<std::size_t>(face_of[plane])][0];
    double top = height(plane, at);
    for (int from = -1; from != at;) {
      from = at;
      for (int k = first[static_cast<std::size_t>(from)]; k < first[static_cast<std::size_t>(from) + 1];
           ++k) {
        const int b = out[static_cast<std::size_t>(k)].to;
        const double h = height(plane, b);
        if (h > top) top = h, at = b;
      }
    }
    if (top > slack(static_cast<std::size_t>(at))) return "a vertex outside a plane";
  }
  return {};
}

}  // namespace topomap::polytope
