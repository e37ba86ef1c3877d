#include "polytope/convexify.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "polytope/seeded_hull.hpp"

namespace topomap::polytope {

double clipped_tetra_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            const Eigen::Vector3d& n, double offset) {
  auto tetra = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r,
                  const Eigen::Vector3d& s) { return std::abs((q - p).dot((r - p).cross(s - p))) / 6.0; };
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const double whole = std::abs(a.dot(b.cross(c))) / 6.0;
  const Eigen::Vector3d* v[3] = {&a, &b, &c};
  double d[3];  // signed distances beyond the plane; the apex is at -offset
  int beyond[3], inside[3], n_beyond = 0, n_inside = 0;
  for (int k = 0; k < 3; ++k) {
    d[k] = n.dot(*v[k]) - offset;
    if (d[k] > 0.0)
      beyond[n_beyond++] = k;
    else
      inside[n_inside++] = k;
  }
  // Where the plane crosses the edge from p (distance dp <= 0) to q (distance dq > 0).
  auto cross = [](const Eigen::Vector3d& p, double dp, const Eigen::Vector3d& q,
                  double dq) -> Eigen::Vector3d { return p + (-dp / (dq - dp)) * (q - p); };
  if (n_beyond == 0) return whole;
  if (n_beyond == 3) {  // the corner at the apex is kept
    double kept = whole;
    for (int k = 0; k < 3; ++k) kept *= offset / (d[k] + offset);
    return kept;
  }
  if (n_beyond == 1) {  // the corner at the vertex beyond is cut off
    const int x = beyond[0];
    double cut = whole * d[x] / (d[x] + offset);
    for (int k = 0; k < 2; ++k) cut *= d[x] / (d[x] - d[inside[k]]);
    return std::max(0.0, whole - cut);
  }
  // Two beyond (x, y), the apex and z kept: a prism with triangles (o, o->x, o->y) and (z, z->x, z->y).
  const int x = beyond[0], y = beyond[1], z = inside[0];
  const Eigen::Vector3d ox = cross(o, -offset, *v[x], d[x]), oy = cross(o, -offset, *v[y], d[y]);
  const Eigen::Vector3d zx = cross(*v[z], d[z], *v[x], d[x]), zy = cross(*v[z], d[z], *v[y], d[y]);
  return tetra(o, ox, oy, *v[z]) + tetra(ox, oy, *v[z], zy) + tetra(ox, *v[z], zx, zy);
}

namespace {

/// A facet counts as pushed by an input point when its plane moved by more than this, metres per metre
/// of its distance from the query (1e-9 m near the query: far above rounding, far below any real gap).
constexpr double kMinPush_m = 1e-9;
/// Facets whose unit normals differ by at most this and whose offsets by at most this per metre lie in one
/// plane (rounding of coplanar points' triangles is about 1e-15).
constexpr double kCoplanar = 1e-9;

/// Re-orients the planes of the facets in `chosen` (each is bound by an input point, its normal taken from
/// box points): per facet a compass search over normals n, its offset min_{w in its cone} n.w over the
/// cone's input star vertices (each stays outside, as the paper's push keeps them), maximising the volume
/// the plane keeps of a stand-in for the polytope: every facet's cone from the query cut at its pushed
/// plane, the facet's own cone uncut. The facet's own normal is the starting point, so the stand-in never
/// loses volume. Each facet is searched alone (the stand-in keeps the others' paper planes): searching
/// them against the others' cones uncut tilted planes into each other (KITTI mean 353 m^3 against 383).
void orient_by_volume(const std::vector<Eigen::Vector3d>& star, const std::vector<PointRef>& star_refs,
                      const ConvexHull3& hull, const std::vector<int>& cone_start,
                      const std::vector<int>& cone_members, const std::vector<std::vector<int>>& groups,
                      Planes& planes) {
  const auto& triangles = hull.triangles();
  const std::size_t n_facets = triangles.size();
  struct Cone {
    std::array<Eigen::Vector3d, 3> v;  ///< the tetrahedron (query, v0, v1, v2)
    double volume;                     ///< m^3
    double reach;                      ///< largest |v_k|: a plane at least this far from the query keeps all
  };
  // Each facet's cone from the query cut at its pushed plane, farthest reaching first: a plane at offset d
  // (its distance from the query) cuts only cones that reach beyond d.
  thread_local std::vector<Cone> cones;
  cones.resize(n_facets);
  auto make_cone = [&](std::size_t i, double scale) {
    Cone c;
    for (int k = 0; k < 3; ++k) c.v[k] = scale * star[triangles[i][k]];
    c.volume = std::abs(c.v[0].dot(c.v[1].cross(c.v[2]))) / 6.0;
    c.reach = std::max({c.v[0].norm(), c.v[1].norm(), c.v[2].norm()});
    return c;
  };
  for (std::size_t i = 0; i < n_facets; ++i) cones[i] = make_cone(i, planes[i].offset / hull.offsets()[i]);
  std::sort(cones.begin(), cones.end(), [](const Cone& x, const Cone& y) { return x.reach > y.reach; });
  // Volume a plane takes off a cone.
  auto cut = [](const Cone& c, const Eigen::Vector3d& n, double offset) {
    if (n.dot(c.v[0]) <= offset && n.dot(c.v[1]) <= offset && n.dot(c.v[2]) <= offset) return 0.0;
    return c.volume - clipped_tetra_volume(c.v[0], c.v[1], c.v[2], n, offset);
  };
  for (const std::vector<int>& group : groups) {
    auto offset_of = [&](const Eigen::Vector3d& n, int& binding) {
      double offset = std::numeric_limits<double>::infinity();
      for (int facet : group) {
        for (int m = cone_start[facet]; m < cone_start[facet + 1]; ++m) {
          const double depth = n.dot(star[cone_members[m]]);
          if (depth < offset) offset = depth, binding = cone_members[m];
        }
      }
      return offset;
    };
    // The group's own cones count uncut (their cut is what is being chosen), the others at their planes.
    std::vector<Cone> own, own_cut;
    for (int facet : group) {
      own.push_back(make_cone(static_cast<std::size_t>(facet), 1.0));
      own_cut.push_back(
          make_cone(static_cast<std::size_t>(facet), planes[facet].offset / hull.offsets()[facet]));
    }
    auto kept = [&](const Eigen::Vector3d& n, double offset) {
      double loss = 0.0;
      for (const Cone& c : cones) {
        if (c.reach <= offset) break;
        loss += cut(c, n, offset);
      }
      // own_cut is among `cones`: count the uncut cones instead.
      double volume = -loss;
      for (std::size_t g = 0; g < own.size(); ++g)
        volume += own[g].volume - cut(own[g], n, offset) - (own_cut[g].volume - cut(own_cut[g], n, offset));
      return volume;
    };
    const int facet = group.front();
    Eigen::Vector3d best_n = planes[facet].n;
    int own_binding = -1, best_binding = -1;  // best_binding: of the best tilted plane, if any
    double best_offset = offset_of(best_n, own_binding);
    double best = kept(best_n, best_offset);
    const double min_offset = 0.25 * best_offset;  // a tilt may not bring the plane much nearer the query
    // Compass search on the sphere of normals: steps of 0.4 (22 degrees) down to 0.025 (1.4 degrees), four
    // directions each, turned by 45 degrees from one step size to the next. Four directions instead of eight
    // gave the same volume on the KITTI scans (384 against 383 m^3) at half the cost.
    // The search directions come from one sideways axis fixed per facet and projected on the current
    // normal: Eigen's unitOrthogonal() switches axes where two components of its argument are equal, so
    // a rounding-level change of the normal (a cloud moved 1e6 m away) could turn the whole search.
    const Eigen::Vector3d sideways = planes[facet].n.unitOrthogonal();
    int level = 0;
    for (double step = 0.4; step > 0.02; step *= 0.5, ++level) {
      for (bool moved = true; moved;) {
        moved = false;
        const Eigen::Vector3d e1 = (sideways - sideways.dot(best_n) * best_n).normalized();
        const Eigen::Vector3d e2 = best_n.cross(e1);
        const Eigen::Vector3d centre = best_n;
        for (int k = 0; k < 4; ++k) {
          const double angle = (k + 0.5 * (level % 2)) * M_PI / 2.0;
          const Eigen::Vector3d n =
              (centre + step * (std::cos(angle) * e1 + std::sin(angle) * e2)).normalized();
          int binding = -1;
          const double offset = offset_of(n, binding);
          if (!(offset > min_offset)) continue;
          const double volume = kept(n, offset);
          if (volume > best + 1e-9 * std::abs(best) + 1e-12)  // strictly more (m^3): the search ends
            best = volume, best_n = n, best_offset = offset, best_binding = binding, moved = true;
        }
      }
    }
    if (best_binding < 0) continue;  // the group's own plane was best
    for (int member : group) {
      Plane& p = planes[member];
      p.n = best_n;
      p.offset = best_offset;
      p.source.kind = PlaneSource::Kind::fixed;
      p.source.fixed_normal = best_n;
      p.source.offset_ref = star_refs[best_binding];
    }
  }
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
  thread_local std::vector<std::pair<int, int>> in_cone;  // (facet, input star vertex in its cone)
  in_cone.clear();
  auto push = [&](int facet, std::size_t v) {
    if (star_refs[v].kind == PointRef::Kind::input) in_cone.emplace_back(facet, static_cast<int>(v));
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
    const double x_norm = x.norm();
    for (int g : hull.neighbors()[facet]) {
      const auto& t = triangles[g];
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const double scale = star_norm[t[k]] * star_norm[t[(k + 1) % 3]] * x_norm;
        inside = hull.edge_normals()[g][k].dot(x) >= -1e-9 * scale;
      }
      if (inside) push(g, v);
    }
  }
  // A facet with a box point among its vertices whose plane an input point binds: the orientation came from
  // virtual points, the constraint from a measured one (KITTI: the box floor's facets pushed up to points
  // 0.5 m below the sensor, a horizontal plane where a tilted one keeps far more).
  std::vector<int> chosen;
  for (std::size_t i = 0; i < n_facets; ++i) {
    const auto& refs = planes[i].source.normal_refs;
    const bool virtual_normal = refs[0].kind == PointRef::Kind::box || refs[1].kind == PointRef::Kind::box ||
                                refs[2].kind == PointRef::Kind::box;
    // Pushed by more than rounding: a duplicate of a hull vertex "pushes" its facets by 1e-16 m, and
    // re-orienting on that would make the result depend on rounding (a cloud moved 1e6 m away).
    const double push_m = hull.offsets()[i] - planes[i].offset;
    if (virtual_normal && planes[i].source.offset_ref.kind == PointRef::Kind::input &&
        push_m > kMinPush_m * (1.0 + hull.offsets()[i]))
      chosen.push_back(static_cast<int>(i));
  }
  if (chosen.empty()) return planes;
  // Each chosen facet with every facet in its plane (the box's faces are sampled on a grid, so their
  // facets are coplanar and triangulated one way or another by rounding): the group is searched as one,
  // over the union of its cones, so that the result does not depend on that triangulation.
  std::vector<std::vector<int>> groups;
  std::vector<char> grouped(n_facets, 0);
  for (int i : chosen) {
    if (grouped[i]) continue;
    const double tolerance_m = kCoplanar * (1.0 + hull.offsets()[i]);
    std::vector<int> group;
    for (std::size_t j = 0; j < n_facets; ++j) {
      if (!grouped[j] && (hull.normals()[j] - hull.normals()[i]).norm() <= kCoplanar &&
          std::abs(hull.offsets()[j] - hull.offsets()[i]) <= tolerance_m) {
        grouped[j] = 1;
        group.push_back(static_cast<int>(j));
      }
    }
    groups.push_back(std::move(group));
  }
  for (const auto& group : groups)  // the facets' own input vertices stay outside the re-oriented plane too
    for (int i : group)
      for (int k = 0; k < 3; ++k)
        if (star_refs[triangles[i][k]].kind == PointRef::Kind::input)
          in_cone.emplace_back(i, triangles[i][k]);
  std::sort(in_cone.begin(), in_cone.end());
  std::vector<int> cone_start(n_facets + 1, 0), cone_members(in_cone.size());
  for (std::size_t m = 0; m < in_cone.size(); ++m) {
    ++cone_start[in_cone[m].first + 1];
    cone_members[m] = in_cone[m].second;
  }
  for (std::size_t i = 0; i < n_facets; ++i) cone_start[i + 1] += cone_start[i];
  orient_by_volume(star_local, star_refs, hull, cone_start, cone_members, groups, planes);
  return planes;
}

}  // namespace topomap::polytope
