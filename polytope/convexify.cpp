#include "polytope/convexify.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "polytope/convexify_orient.hpp"
#include "polytope/seeded_hull.hpp"

namespace topomap::polytope {

double clipped_tetra_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            const Eigen::Vector3d& n, double offset) {
  const double whole = std::abs(a.dot(b.cross(c))) / 6.0;
  return whole * clipped_tetra_fraction(n.dot(a), n.dot(b), n.dot(c), offset);
}

namespace {

/// A face counts as pushed by an input point when its plane moved by more than this, metres per metre of
/// its distance from the query (1e-9 m near the query: far above rounding, far below any real gap).
constexpr double kMinPush_m = 1e-9;

/// A point is in a facet's closed cone when on the inner side of each side plane, or within this of it
/// relative to the lengths involved (dimensionless: the side normal is the cross product of two star
/// vertices, so its dot with x is in m^3 and is compared with kConeSlack x |a| |b| |x|; rounding of the cross
/// products is ~1e-16 of that).
constexpr double kConeSlack = 1e-9;

/// Whether x (norm x_norm) is in facet g's closed cone from the query (kConeSlack).
bool in_cone(const ConvexHull3& hull, const std::vector<double>& star_norm, int g, const Eigen::Vector3d& x,
             double x_norm) {
  const auto& t = hull.triangles()[g];
  for (int k = 0; k < 3; ++k) {
    const double scale = star_norm[t[k]] * star_norm[t[(k + 1) % 3]] * x_norm;
    if (hull.edge_normals()[g][k].dot(x) < -kConeSlack * scale) return false;
  }
  return true;
}

}  // namespace

Planes convexify(const std::vector<Eigen::Vector3d>& star_local, const std::vector<PointRef>& star_refs,
                 double tolerance, ConvexHull3& hull) {
  thread_local ConvexHull3 seed_scratch;
  if (!seeded_hull(star_local, tolerance, seed_scratch, hull))
    throw std::logic_error("convexify: the star-convex polytope's vertices are flat");
  const auto& triangles = hull.triangles();
  const std::size_t n_facets = triangles.size();
  Planes planes(n_facets);
  for (std::size_t i = 0; i < n_facets; ++i) {
    const double d = hull.offsets()[i];
    if (!(d > 0.0)) throw std::logic_error("convexify: the query is not strictly inside the star polytope");
    Plane& p = planes[i];
    p.n = hull.normals()[i];
    p.offset = d;
    p.source.kind = PlaneSource::Kind::facet;
    for (int k = 0; k < 3; ++k) p.source.normal_refs[k] = star_refs[triangles[i][k]];
    p.source.offset_ref = star_refs[triangles[i][0]];
  }
  std::vector<double> star_norm(star_local.size());
  for (std::size_t v = 0; v < star_local.size(); ++v) star_norm[v] = star_local[v].norm();
  std::vector<char> on_hull(star_local.size(), 0);
  for (int v : hull.vertices()) on_hull[v] = 1;
  auto push = [&](int facet, std::size_t v) {
    const double depth = planes[facet].n.dot(star_local[v]);
    if (depth < planes[facet].offset) {
      planes[facet].offset = depth;
      planes[facet].source.offset_ref = star_refs[v];
    }
  };
  int facet = 0;
  for (std::size_t v = 0; v < star_local.size(); ++v) {
    if (on_hull[v]) continue;  // a vertex of H is on its own facets' planes: it pushes nothing
    const Eigen::Vector3d& x = star_local[v];
    facet = hull.locate(x, facet);  // the facet whose cone (apex: the query) holds x
    push(facet, v);
    // A vertex on a cone boundary belongs to the neighbouring cone as well.
    for (int g : hull.neighbors()[facet])
      if (in_cone(hull, star_norm, g, x, star_norm[v])) push(g, v);
  }
  // A face of H with a box point among its vertices whose plane an input point binds: the orientation came
  // from virtual points, the constraint from a measured one (KITTI: the box floor pushed up to points 0.5 m
  // below the sensor, a horizontal plane where a tilted one keeps far more). Faces, not facets: the box's
  // faces are sampled on a grid, so their facets are coplanar and triangulated one way or another by
  // rounding, and the choice of plane must not depend on that (a cloud moved 1e6 m away).
  thread_local detail::HullFaces faces;
  detail::coplanar_faces(hull, faces);
  thread_local detail::OrientInput in;
  in.star = &star_local, in.hull = &hull, in.faces = &faces;
  in.face_offset.assign(static_cast<std::size_t>(faces.count()), std::numeric_limits<double>::infinity());
  std::vector<int> chosen;
  for (int f = 0; f < faces.count(); ++f) {
    bool virtual_normal = false;
    const PointRef* binding = nullptr;
    for (int k = faces.start[f]; k < faces.start[f + 1]; ++k) {
      const Plane& p = planes[faces.facets[k]];
      for (const PointRef& r : p.source.normal_refs)
        virtual_normal = virtual_normal || r.kind == PointRef::Kind::box;
      if (p.offset < in.face_offset[f]) in.face_offset[f] = p.offset, binding = &p.source.offset_ref;
    }
    // Pushed by more than rounding: a duplicate of a hull vertex "pushes" its facets by 1e-16 m, and
    // re-orienting on that would make the result depend on rounding.
    const double d = hull.offsets()[faces.facets[faces.start[f]]];
    if (virtual_normal && binding->kind == PointRef::Kind::input &&
        d - in.face_offset[f] > kMinPush_m * (1.0 + d))
      chosen.push_back(f);
  }
  if (chosen.empty()) return planes;
  // Per chosen face, the input star vertices in its cone, closed (a vertex within rounding of its side
  // counts). Not from the facets the push above located them in: a vertex on the face's rim lies on the side
  // of several cones, and which of them the walk and the neighbour test find depends on how the rim is
  // triangulated (and qhull, when it takes over, triangulates it quite differently). The face is a convex
  // polygon, so its cone is the intersection of the half-spaces of its rim edges' side planes (through the
  // query), whatever the triangulation inside: each vertex is tested against those. A vertex counted in too
  // many cones only constrains the plane more; each one in the face's cone must stay outside.
  in.cone_start.assign(1, 0);
  in.cone_members.clear();
  struct RimEdge {
    Eigen::Vector3d normal;  ///< a x b for the rim edge (a, b): into the face's cone, not unit
    double scale;            ///< |a| |b|, metres^2
  };
  std::vector<RimEdge> rim;
  for (int f : chosen) {
    rim.clear();
    for (int k = faces.start[f]; k < faces.start[f + 1]; ++k) {
      const int g = faces.facets[k];
      for (int e = 0; e < 3; ++e) {
        const int across = hull.neighbors()[g][e];
        if (across >= 0 && faces.face_of[across] == f) continue;
        const double scale = star_norm[triangles[g][e]] * star_norm[triangles[g][(e + 1) % 3]];
        rim.push_back({hull.edge_normals()[g][e], scale});
      }
    }
    const Eigen::Vector3d& n = hull.normals()[faces.facets[faces.start[f]]];
    for (std::size_t v = 0; v < star_local.size(); ++v) {
      const Eigen::Vector3d& x = star_local[v];
      if (star_refs[v].kind != PointRef::Kind::input || !(n.dot(x) > 0.0)) continue;
      bool inside = true;
      for (std::size_t r = 0; r < rim.size() && inside; ++r)
        inside = rim[r].normal.dot(x) >= -kConeSlack * rim[r].scale * star_norm[v];
      if (inside) in.cone_members.push_back(static_cast<int>(v));
    }
    in.cone_start.push_back(static_cast<int>(in.cone_members.size()));
  }
  detail::orient_faces(in, star_refs, chosen, planes);
  return planes;
}

}  // namespace topomap::polytope
