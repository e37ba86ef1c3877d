#include "polytope/convexify.hpp"

#include <stdexcept>

#include "polytope/seeded_hull.hpp"

namespace topomap::polytope {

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
  return planes;
}

}  // namespace topomap::polytope
