#include "polytope/redundancy.hpp"

#include <algorithm>
#include <cmath>

#include "polytope/seeded_hull.hpp"

namespace topomap::polytope {

namespace {
/// Vertices of a polytope meeting more than three planes appear once per dual facet: merges them and returns,
/// for each input point, the index of its merged point.
std::vector<int> merge_close(std::vector<Eigen::Vector3d>& points, double tolerance) {
  std::vector<int> order(points.size()), id(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return points[a].x() < points[b].x(); });
  std::vector<Eigen::Vector3d> merged;
  for (int i : order) {
    const Eigen::Vector3d& p = points[i];
    int found = -1;
    for (int m = static_cast<int>(merged.size()) - 1; m >= 0 && p.x() - merged[m].x() <= tolerance; --m)
      if ((p - merged[m]).lpNorm<Eigen::Infinity>() <= tolerance) {
        found = m;
        break;
      }
    if (found < 0) {
      found = static_cast<int>(merged.size());
      merged.push_back(p);
    }
    id[i] = found;
  }
  points.swap(merged);
  return id;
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
  unique.reserve(planes.size());
  for (std::size_t i = 0; i < planes.size(); ++i)
    if (!dropped[i]) unique.push_back(planes[i]);
  return unique;
}

}  // namespace

bool remove_redundant(const Planes& all_planes, const Eigen::Vector3d& centre, ConvexHull3& hull,
                      Planes& kept, std::vector<Eigen::Vector3d>& vertices,
                      std::vector<std::vector<int>>& faces) {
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
  thread_local ConvexHull3 seed_scratch;
  if (!seeded_hull(dual, 1e-11 * scale, seed_scratch, hull)) return false;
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
  const std::vector<int> vertex_of_facet = merge_close(vertices, 1e-9);
  // Each plane's face: the (merged) vertices of the dual facets around its dual point. Fewer than three means
  // it touches the polytope in an edge or a vertex only: redundant too (the caller verifies the points
  // again).
  // The facets around each dual point, as one flat table (start[i] .. start[i + 1] for plane i).
  std::vector<int> start(planes.size() + 1, 0);
  for (const auto& t : hull.triangles())
    for (int i : t) ++start[i + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<int> around(static_cast<std::size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < hull.triangles().size(); ++f)
    for (int i : hull.triangles()[f]) around[fill[i]++] = vertex_of_facet[f];
  Planes with_faces;
  with_faces.reserve(hull.vertices().size());
  std::size_t n_faces = 0;
  for (int i : hull.vertices()) {
    const auto first = around.begin() + start[i];
    auto last = around.begin() + start[i + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    if (last - first < 3) continue;
    with_faces.push_back(planes[i]);
    if (faces.size() <= n_faces) faces.emplace_back();
    faces[n_faces++].assign(first, last);  // reuses the face's buffer from the last call
  }
  faces.resize(n_faces);
  kept.swap(with_faces);
  return kept.size() >= 4;
}

}  // namespace topomap::polytope
