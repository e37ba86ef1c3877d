// The exact fallback of the halfspace intersection: CGAL's halfspace_intersection_3 with an exact kernel.
// The one file of the product that includes CGAL (its headers are heavy and its number types slow: it runs
// only when the floating-point result failed its check, see halfspace_intersection.cpp).
#include <CGAL/Convex_hull_3/dual/halfspace_intersection_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "polytope/halfspace_intersection_internal.hpp"

namespace topomap::polytope {

namespace {

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using Predicates = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Whether the intersection of the planes is bounded: the origin strictly inside the hull of the unit
/// normals (else some direction d has n_i.d <= 0 for every plane). The normals are input doubles, so the
/// exact predicates of the inexact-constructions kernel decide it exactly.
bool bounded(const Planes& planes) {
  std::vector<Predicates::Point_3> normals;
  normals.reserve(planes.size());
  for (const Plane& p : planes) normals.emplace_back(p.n.x(), p.n.y(), p.n.z());
  CGAL::Polyhedron_3<Predicates> hull;
  CGAL::convex_hull_3(normals.begin(), normals.end(), hull);
  if (!hull.is_closed() || hull.size_of_facets() < 4) return false;  // the normals span no 3D hull
  const Predicates::Point_3 origin(0.0, 0.0, 0.0);
  CGAL::Orientation side = CGAL::ZERO;
  for (auto f = hull.facets_begin(); f != hull.facets_end(); ++f) {
    auto h = f->facet_begin();
    const auto& a = h->vertex()->point();
    const auto& b = (++h)->vertex()->point();
    const auto& c = (++h)->vertex()->point();
    const CGAL::Orientation o = CGAL::orientation(a, b, c, origin);
    if (o == CGAL::ZERO || (side != CGAL::ZERO && o != side)) return false;
    side = o;
  }
  return true;
}

}  // namespace

bool exact_halfspace_intersection(const Planes& planes, const Eigen::Vector3d& interior,
                                  HalfspaceIntersection& out) {
  out.vertices.clear();
  out.vertex_error_m.clear();
  out.faces.clear();
  out.face_plane.clear();
  out.volume_m3 = 0.0;
  const Exact::Point_3 origin(interior.x(), interior.y(), interior.z());
  std::vector<Exact::Plane_3> exact_planes;
  exact_planes.reserve(planes.size());
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const Plane& p = planes[i];
    exact_planes.emplace_back(p.n.x(), p.n.y(), p.n.z(), -p.offset);
    if (!exact_planes.back().has_on_negative_side(origin)) {
      out.problem = "the interior point is not strictly inside plane " + std::to_string(i) + " (exactly)";
      return false;
    }
  }
  if (!bounded(planes)) {
    out.problem = "the planes do not bound a region (unbounded, exactly)";
    return false;
  }
  CGAL::Polyhedron_3<Exact> polyhedron;
  CGAL::halfspace_intersection_3(exact_planes.begin(), exact_planes.end(), polyhedron,
                                 boost::make_optional(origin));
  // CGAL's facets, as loops of exact points. A vertex where more than three planes meet is one primal
  // vertex per dual facet: equal points are merged below.
  std::vector<std::vector<Exact::Point_3>> loops;
  for (auto f = polyhedron.facets_begin(); f != polyhedron.facets_end(); ++f) {
    std::vector<Exact::Point_3> loop;
    auto h = f->facet_begin();
    do {
      const Exact::Point_3& p = h->vertex()->point();
      if (loop.empty() || (loop.back() != p && loop.front() != p)) loop.push_back(p);
    } while (++h != f->facet_begin());
    if (loop.size() >= 3) loops.push_back(std::move(loop));  // fewer: a plane touching in an edge only
  }
  // The output does not depend on CGAL's order of facets and vertices (which follows memory addresses, so
  // it changes from run to run): vertices in the lexicographic order of their exact points, each face
  // starting at its lowest vertex, faces in the order of their planes.
  std::map<Exact::Point_3, int> index;  // exact points order lexicographically
  for (const auto& loop : loops)
    for (const Exact::Point_3& p : loop) index.emplace(p, 0);
  std::vector<Exact::Point_3> exact_vertices;
  for (auto& [point, i] : index) {
    i = static_cast<int>(exact_vertices.size());
    exact_vertices.push_back(point);
  }
  std::vector<std::pair<int, std::vector<int>>> faces;  // (plane, loop)
  Exact::FT volume = 0;
  for (const auto& loop : loops) {
    std::vector<int> face;
    for (const Exact::Point_3& p : loop) face.push_back(index.at(p));
    std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    // The plane of the face: the first input plane that has every face vertex on it, exactly.
    int plane = -1;
    for (std::size_t i = 0; i < exact_planes.size() && plane < 0; ++i) {
      bool on = true;
      for (int v : face) on = on && exact_planes[i].has_on(exact_vertices[static_cast<std::size_t>(v)]);
      if (on) plane = static_cast<int>(i);
    }
    if (plane < 0) {
      out.problem = "an exact face lies on none of the planes";
      return false;
    }
    for (std::size_t k = 1; k + 1 < face.size(); ++k)  // CGAL orients every facet the same way
      volume += CGAL::volume(origin, exact_vertices[static_cast<std::size_t>(face[0])],
                             exact_vertices[static_cast<std::size_t>(face[k])],
                             exact_vertices[static_cast<std::size_t>(face[k + 1])]);
    faces.emplace_back(plane, std::move(face));
  }
  std::sort(faces.begin(), faces.end());
  for (auto& [plane, face] : faces) {
    out.faces.push_back(std::move(face));
    out.face_plane.push_back(plane);
  }
  // The doubles nearest the exact values: a lazy number's own approximation depends on how it was
  // evaluated, so it is not the same from run to run.
  out.volume_m3 = std::abs(CGAL::to_double(CGAL::exact(volume)));
  for (const Exact::Point_3& p : exact_vertices)
    out.vertices.emplace_back(CGAL::to_double(CGAL::exact(p.x())), CGAL::to_double(CGAL::exact(p.y())),
                              CGAL::to_double(CGAL::exact(p.z())));
  // Counter-clockwise seen from outside, as the floating-point result (whatever CGAL's convention); the
  // area vector about the interior point, where coordinates are small.
  for (std::size_t f = 0; f < out.faces.size(); ++f) {
    std::vector<int>& face = out.faces[f];
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < face.size(); ++k)
      area += (out.vertices[static_cast<std::size_t>(face[k])] - interior)
                  .cross(out.vertices[static_cast<std::size_t>(face[(k + 1) % face.size()])] - interior);
    if (area.dot(planes[static_cast<std::size_t>(out.face_plane[f])].n) < 0.0)
      std::reverse(face.begin(), face.end());
  }
  return true;
}

}  // namespace topomap::polytope
