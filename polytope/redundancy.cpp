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
/// Coplanar hull facets give (nearly) identical planes; their dual points would be too close for a
/// well-conditioned dual hull. Keeps the tightest of each group.
Planes without_duplicates(const Planes& planes, double tolerance) {
  std::vector<int> order(planes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return planes[a].n.x() != planes[b].n.x() ? planes[a].n.x() < planes[b].n.x() : a < b;
  });
  std::vector<char> dropped(planes.size(), 0);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Plane& p = planes[order[i]];
    if (dropped[order[i]]) continue;
    for (std::size_t j = i + 1; j < order.size() && planes[order[j]].n.x() - p.n.x() <= tolerance; ++j) {
      const Plane& q = planes[order[j]];
      if (dropped[order[j]] || (q.n - p.n).lpNorm<Eigen::Infinity>() > tolerance ||
          std::abs(q.offset - p.offset) > tolerance)
        continue;
      // Prefer the tighter plane; on a tie the box face, which needs no points to rebuild.
      const bool keep_q = q.offset < p.offset - 1e-15 ||
                          (q.offset <= p.offset + 1e-15 && q.source.kind == PlaneSource::Kind::box);
      dropped[keep_q ? order[i] : order[j]] = 1;
      if (keep_q) break;
    }
  }
  Planes unique;
  for (std::size_t i = 0; i < planes.size(); ++i)
    if (!dropped[i]) unique.push_back(planes[i]);
  return unique;
}

}  // namespace

bool remove_redundant(const Planes& all_planes, const Eigen::Vector3d& centre, ConvexHull3& hull,
                      Planes& kept, std::vector<Eigen::Vector3d>& vertices) {
  const Planes planes = without_duplicates(all_planes, 1e-9);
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
  if (!hull.compute(dual, 1e-11 * scale)) return false;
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
  // A dual vertex on a dual facet's plane is a plane touching the polytope in an edge or a vertex only:
  // redundant too. The caller verifies the points again after this.
  Planes faces;
  for (const Plane& p : kept) {
    int on_plane = 0;
    for (const auto& v : vertices) on_plane += std::abs(p.signed_distance(v)) <= 1e-7 ? 1 : 0;
    if (on_plane >= 3) faces.push_back(p);
  }
  kept.swap(faces);
  return kept.size() >= 4;
}

}  // namespace topomap::polytope
