// The floating-point intersection of halfspaces by the dual convex hull about an interior point, and the
// dispatch to the exact fallback when its result fails the check (halfspace_intersection_check.cpp).
#include "polytope/halfspace_intersection.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "polytope/face_geometry.hpp"
#include "polytope/halfspace_intersection_internal.hpp"
#include "polytope/seeded_hull.hpp"

namespace topomap::polytope {

namespace {

/// Dual hull tolerances, relative to the largest dual point's norm (1 / the smallest depth, 1/m): a dual
/// point this close to a dual facet is on it; a dual facet this close to the dual origin means unbounded.
constexpr double kDualHullTolerance = 1e-11;
constexpr double kDualOriginTolerance = 1e-12;
/// Below this |det| (dimensionless: unit normals) three planes are too close to parallel for Cramer's rule;
/// the vertex is interior + w / h from the dual facet instead.
constexpr double kMinTripleDeterminant = 1e-6;
/// Offsets this close (metres) are equal when choosing which of two duplicate planes to keep.
constexpr double kOffsetTie_m = 1e-15;

std::atomic<std::size_t> exact_fallbacks{0};

/// Vertices of a polytope meeting more than three planes appear once per dual facet: merges them and returns,
/// for each input point, the index of its merged point.
void merge_close(std::vector<Eigen::Vector3d>& points, double tolerance, std::vector<int>& id) {
  std::vector<int> order(points.size());
  id.resize(points.size());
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
}

/// Coplanar hull facets give (nearly) identical planes; their dual points would be too close for a
/// well-conditioned dual hull. The indices of the planes kept: the tightest of each group.
std::vector<int> without_duplicates(const Planes& planes, double tolerance) {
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
      // Prefer the tighter plane; on a tie the box face, which needs no points to rebuild, else the first.
      const bool q_box = q.source.kind == PlaneSource::Kind::box,
                 p_box = p.source.kind == PlaneSource::Kind::box;
      const bool keep_q =
          q.offset < p.offset - kOffsetTie_m || (q.offset <= p.offset + kOffsetTie_m && q_box && !p_box);
      dropped[keep_q ? order[i] : order[j]] = 1;
      if (keep_q) break;
    }
  }
  std::vector<int> unique;
  unique.reserve(planes.size());
  for (std::size_t i = 0; i < planes.size(); ++i)
    if (!dropped[i]) unique.push_back(static_cast<int>(i));
  return unique;
}

/// The dual-hull intersection. Returns false (out.problem) when the planes do not bound a region around
/// `centre`; a result it returns true for still has to pass the check.
bool dual_hull_intersection(const Planes& planes, const Eigen::Vector3d& centre, ConvexHull3& hull,
                            HalfspaceIntersection& out) {
  const std::vector<int> unique = without_duplicates(planes, kDuplicatePlaneTolerance);
  out.vertices.clear();
  out.face_plane.clear();
  out.volume_m3 = 0.0;
  out.exact = false;
  // Depths of the planes below the centre (metres); the dual point of plane i is n_i / depth_i.
  std::vector<double> depth(unique.size());
  std::vector<Eigen::Vector3d> dual(unique.size());
  double scale = 0.0;  // 1 / the smallest depth, 1/m
  for (std::size_t i = 0; i < unique.size(); ++i) {
    const Plane& p = planes[static_cast<std::size_t>(unique[i])];
    depth[i] = p.offset - p.n.dot(centre);
    if (!(depth[i] > 0.0)) {
      out.problem = "the interior point is not strictly inside plane " + std::to_string(unique[i]);
      return false;
    }
    dual[i] = p.n / depth[i];
    scale = std::max(scale, 1.0 / depth[i]);
  }
  thread_local ConvexHull3 seed_scratch;
  if (!seeded_hull(dual, kDualHullTolerance * scale, seed_scratch, hull)) {
    out.problem = "the planes do not bound a region (no 3D dual hull)";
    return false;
  }
  for (std::size_t f = 0; f < hull.triangles().size(); ++f) {
    const double h = hull.offsets()[f];
    if (!(h > kDualOriginTolerance * scale)) {  // the origin is not inside the dual hull
      out.problem = "the planes do not bound a region (unbounded)";
      return false;
    }
    // The three planes' intersection is better conditioned than centre + w / h when the dual facet is thin.
    // Both in the centre's frame: the offsets there are the depths, small beside world coordinates.
    const auto& t = hull.triangles()[f];
    const Eigen::Vector3d &a = planes[unique[t[0]]].n, &b = planes[unique[t[1]]].n,
                          &c = planes[unique[t[2]]].n;
    const Eigen::Vector3d bc = b.cross(c), ca = c.cross(a), ab = a.cross(b);
    const double det = a.dot(bc);
    if (std::abs(det) > kMinTripleDeterminant)
      out.vertices.push_back(centre + (depth[t[0]] * bc + depth[t[1]] * ca + depth[t[2]] * ab) / det);
    else
      out.vertices.push_back(centre + hull.normals()[f] / h);
  }
  thread_local std::vector<int> vertex_of_facet;
  merge_close(out.vertices, std::min(kVertexMergeDistance_m, kMergePerDepth / scale), vertex_of_facet);
  // The facets around each dual point, as one flat table (start[i] .. start[i + 1] for plane i).
  std::vector<int> start(unique.size() + 1, 0);
  for (const auto& t : hull.triangles())
    for (int i : t) ++start[i + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<int> around(static_cast<std::size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < hull.triangles().size(); ++f)
    for (int i : hull.triangles()[f]) around[fill[i]++] = vertex_of_facet[f];
  // Each plane's face: the (merged) vertices of the dual facets around its dual point. Fewer than three means
  // it touches the polytope in an edge or a vertex only: redundant.
  std::size_t n_faces = 0;
  for (int i : hull.vertices()) {
    const auto first = around.begin() + start[i];
    auto last = around.begin() + start[i + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    if (last - first < 3) continue;
    if (out.faces.size() <= n_faces) out.faces.emplace_back();
    std::vector<int>& face = out.faces[n_faces++];
    face.assign(first, last);  // reuses the face's buffer from the last call
    const Plane& plane = planes[static_cast<std::size_t>(unique[i])];
    out.volume_m3 += order_face_loop(plane.n, out.vertices, face) * depth[i] / 3.0;
    out.face_plane.push_back(unique[i]);
  }
  out.faces.resize(n_faces);
  return true;
}

}  // namespace

bool intersect_halfspaces(const Planes& planes, const Eigen::Vector3d& interior, ConvexHull3& hull,
                          HalfspaceIntersection& out) {
  out.problem.clear();
  if (!dual_hull_intersection(planes, interior, hull, out)) return false;
  const std::string why = check_intersection(planes, interior, out);
  if (why.empty()) return true;
  // The floating-point result contradicts itself (nearly parallel planes, thin slabs): exact arithmetic.
  exact_fallbacks.fetch_add(1, std::memory_order_relaxed);
  if (!exact_halfspace_intersection(planes, interior, out)) {
    out.problem = "floating point failed its check (" + why + "), and the exact fallback: " + out.problem;
    return false;
  }
  out.exact = true;
  return true;
}

bool intersect_halfspaces(const Planes& planes, const Eigen::Vector3d& interior, HalfspaceIntersection& out) {
  thread_local ConvexHull3 hull;
  return intersect_halfspaces(planes, interior, hull, out);
}

bool intersect_halfspaces(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b,
                          const Eigen::Vector3d& interior, HalfspaceIntersection& out) {
  thread_local Planes planes;
  planes.resize(static_cast<std::size_t>(A.rows()));
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    Plane& p = planes[static_cast<std::size_t>(i)];
    p.n = A.row(i).transpose();
    p.offset = b(i);
    p.source = PlaneSource();  // no sources: of duplicate rows the first is kept
  }
  return intersect_halfspaces(planes, interior, out);
}

std::size_t exact_fallback_count() {
  return exact_fallbacks.load(std::memory_order_relaxed);
}

}  // namespace topomap::polytope
