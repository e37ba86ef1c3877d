#include "polytope/redundancy.hpp"

#include <algorithm>
#include <cmath>

namespace topomap::polytope {

namespace {
/// Vertices of a polytope meeting more than three planes appear once per dual facet: merge them.
void merge_close(std::vector<Eigen::Vector3d>& points, double tolerance) {
  std::sort(points.begin(), points.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.x() < b.x(); });
  std::vector<Eigen::Vector3d> merged;
  for (const Eigen::Vector3d& p : points) {
    bool duplicate = false;
    for (auto it = merged.rbegin(); it != merged.rend() && p.x() - it->x() <= tolerance; ++it)
      if ((p - *it).lpNorm<Eigen::Infinity>() <= tolerance) {
        duplicate = true;
        break;
      }
    if (!duplicate) merged.push_back(p);
  }
  points.swap(merged);
}
}  // namespace

bool remove_redundant(const Planes& planes, const Eigen::Vector3d& centre, ConvexHull3& hull, Planes& kept,
                      std::vector<Eigen::Vector3d>& vertices) {
  kept.clear();
  vertices.clear();
  std::vector<Eigen::Vector3d> dual(planes.size());
  double scale = 0.0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const double depth = planes[i].offset - planes[i].n.dot(centre);
    if (!(depth > 0.0)) return false;
    dual[i] = planes[i].n / depth;
    scale = std::max(scale, 1.0 / depth);
  }
  if (!hull.compute(dual, 1e-12 * scale)) return false;
  for (int i : hull.vertices()) kept.push_back(planes[i]);
  for (std::size_t f = 0; f < hull.triangles().size(); ++f) {
    const double h = hull.offsets()[f];
    if (!(h > 1e-12 * scale)) return false;  // the origin is not inside the dual hull: unbounded
    // The three planes' intersection is better conditioned than centre + w / h when the dual facet is thin.
    const auto& t = hull.triangles()[f];
    const Plane &a = planes[t[0]], &b = planes[t[1]], &c = planes[t[2]];
    const Eigen::Vector3d bc = b.n.cross(c.n), ca = c.n.cross(a.n), ab = a.n.cross(b.n);
    const double det = a.n.dot(bc);
    if (std::abs(det) > 1e-6)
      vertices.push_back((a.offset * bc + b.offset * ca + c.offset * ab) / det);
    else
      vertices.push_back(centre + hull.normals()[f] / h);
  }
  merge_close(vertices, 1e-9);
  return true;
}

}  // namespace topomap::polytope
