#include "polytope/convexify.hpp"

#include <stdexcept>

namespace topomap::polytope {

Planes convexify(const std::vector<Eigen::Vector3d>& star_local, const std::vector<PointRef>& star_refs,
                 double tolerance, ConvexHull3& hull) {
  if (!hull.compute(star_local, tolerance))
    throw std::logic_error("convexify: the star-convex polytope's vertices are flat");
  const auto& triangles = hull.triangles();
  const std::size_t n_facets = triangles.size();
  Planes planes(n_facets);
  // Scaled normals n_i / d_i: the ray from the query through v leaves H through the facet maximising v.(n_i/d_i).
  std::vector<Eigen::Vector3d> scaled(n_facets);
  for (std::size_t i = 0; i < n_facets; ++i) {
    const double d = hull.offsets()[i];
    if (!(d > 0.0)) throw std::logic_error("convexify: the query is not strictly inside the star polytope");
    Plane& p = planes[i];
    p.n = hull.normals()[i];
    p.offset = d;
    p.source.kind = PlaneSource::Kind::facet;
    for (int k = 0; k < 3; ++k) p.source.normal_refs[k] = star_refs[triangles[i][k]];
    p.source.offset_ref = star_refs[triangles[i][0]];
    scaled[i] = p.n / d;
  }
  std::vector<char> on_hull(star_local.size(), 0);
  for (int v : hull.vertices()) on_hull[v] = 1;
  for (std::size_t v = 0; v < star_local.size(); ++v) {
    if (on_hull[v]) continue;  // a vertex of H is on its own facets' planes: it pushes nothing
    const Eigen::Vector3d& x = star_local[v];
    double best = 0.0;
    for (std::size_t i = 0; i < n_facets; ++i) best = std::max(best, scaled[i].dot(x));
    const double threshold = best * (1.0 - 1e-9);
    for (std::size_t i = 0; i < n_facets; ++i) {
      if (scaled[i].dot(x) < threshold) continue;
      const double depth = planes[i].n.dot(x);
      if (depth < planes[i].offset) {
        planes[i].offset = depth;
        planes[i].source.offset_ref = star_refs[v];
      }
    }
  }
  return planes;
}

}  // namespace topomap::polytope
