// The floating-point intersection of halfspaces by the dual convex hull about an interior point, and the
// dispatch to the exact fallback when its result fails the check (halfspace_intersection_check.cpp).
#include "polytope/halfspace_intersection.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <utility>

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
/// Double precision's unit roundoff (dimensionless) and a safety factor on the rounding bound of a vertex
/// (a few operations each rounding once, taken generously).
constexpr double kEpsilon = 2.220446049250313e-16;
constexpr double kRoundingPerUlp = 16.0;
/// How many of the dual hull's tolerance decisions one vertex's error bound allows for (dimensionless).
constexpr double kDualDecisionsPerVertex = 4.0;

std::atomic<std::size_t> exact_fallbacks{0};

/// Vertices of a polytope meeting more than three planes appear once per dual facet (the dual hull
/// triangulates the coplanar dual points). Merges the vertices of neighbouring dual facets closer than
/// `tolerance` (metres, every coordinate), by union-find over the hull's edges, so that the merge follows
/// the hull's topology and is transitive; returns, for each facet, the index of its merged vertex.
void merge_neighbours(std::vector<Eigen::Vector3d>& points, std::vector<double>& errors,
                      const ConvexHull3& hull, double tolerance, std::vector<int>& id) {
  thread_local std::vector<int> parent;
  parent.resize(points.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  const auto root = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  // A facet joins the group of a neighbour only while alone, and only when within `tolerance` of that group's
  // first facet: every merged vertex stays within `tolerance` of the vertices it replaces (a chain of close
  // vertices would otherwise drift, and the check would find the merged vertex outside a plane).
  thread_local std::vector<char> alone;
  alone.assign(points.size(), 1);
  for (std::size_t t = 0; t < points.size(); ++t)
    for (int u : hull.neighbors()[t]) {
      if (u < 0) continue;
      const int a = root(static_cast<int>(t));
      const auto su = static_cast<std::size_t>(u);
      if (!alone[su] || root(u) == a) continue;
      if ((points[static_cast<std::size_t>(a)] - points[su]).lpNorm<Eigen::Infinity>() > tolerance) continue;
      parent[su] = a;  // u is alone: its own root
      alone[su] = 0;
      alone[static_cast<std::size_t>(a)] = 0;
    }
  id.assign(points.size(), -1);
  thread_local std::vector<Eigen::Vector3d> merged;  // swapped with the output: buffers reused
  thread_local std::vector<double> merged_errors;
  merged.clear();
  merged_errors.clear();
  for (std::size_t t = 0; t < points.size(); ++t) {
    const auto r = static_cast<std::size_t>(root(static_cast<int>(t)));
    if (id[r] < 0) {
      id[r] = static_cast<int>(merged.size());
      merged.push_back(points[r]);
      merged_errors.push_back(errors[r]);
    }
    id[t] = id[r];
    // The merged vertex stands for this one: its uncertainty covers this one's and the move.
    double& e = merged_errors[static_cast<std::size_t>(id[t])];
    e = std::max(e, errors[t] + (points[t] - points[r]).norm());
  }
  errors.swap(merged_errors);
  points.swap(merged);
}

/// The face of dual point `i`: the merged vertices of the dual facets around it, in the hull's own cyclic
/// order (walking across the edge i -> next of each triangle, which turns clockwise about i seen from
/// outside), reversed to counter-clockwise, without repeats of consecutive vertices. Taking the order from
/// the hull's adjacency rather than from angles makes every edge appear in its two faces in opposite
/// directions, however close the vertices are (an angular sort of nearly coincident vertices does not).
void face_around(const ConvexHull3& hull, int i, int first_triangle, const std::vector<int>& vertex_of_facet,
                 std::vector<int>& face) {
  face.clear();
  int t = first_triangle;
  const std::size_t limit = hull.triangles().size();
  for (std::size_t steps = 0; steps <= limit; ++steps) {
    const auto& tri = hull.triangles()[static_cast<std::size_t>(t)];
    const int k = tri[0] == i ? 0 : tri[1] == i ? 1 : 2;
    const int v = vertex_of_facet[static_cast<std::size_t>(t)];
    if (face.empty() || face.back() != v) face.push_back(v);
    t = hull.neighbors()[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
    if (t < 0) break;  // an open hull: the check rejects the result
    if (t == first_triangle) break;
  }
  while (face.size() > 1 && face.front() == face.back()) face.pop_back();
  std::reverse(face.begin(), face.end());
}

/// Coplanar hull facets give (nearly) identical planes; their dual points would be too close for a
/// well-conditioned dual hull. `unique`: the indices of the planes kept, the tightest of each group. Depths
/// are compared (offsets in the centre's frame), so that a dropped plane is within tolerance x (1 + |x -
/// centre|_1) of its kept twin at any x, however far the frame's origin is (check_intersection allows that).
void without_duplicates(const Planes& planes, const Eigen::Vector3d& centre, double tolerance,
                        std::vector<int>& unique) {
  // Sorted by the normal's x (then index): duplicates are neighbours within `tolerance` in x.
  thread_local std::vector<std::pair<double, int>> by_x;
  by_x.resize(planes.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = {planes[i].n.x(), static_cast<int>(i)};
  std::sort(by_x.begin(), by_x.end());
  thread_local std::vector<char> dropped;
  dropped.assign(planes.size(), 0);
  for (std::size_t i = 0; i < by_x.size(); ++i) {
    const int pi = by_x[i].second;
    const Plane& p = planes[static_cast<std::size_t>(pi)];
    if (dropped[pi]) continue;
    for (std::size_t j = i + 1; j < by_x.size() && by_x[j].first - by_x[i].first <= tolerance; ++j) {
      const int qi = by_x[j].second;
      const Plane& q = planes[static_cast<std::size_t>(qi)];
      const double p_depth = p.offset - p.n.dot(centre), q_depth = q.offset - q.n.dot(centre);
      if (dropped[qi] || (q.n - p.n).lpNorm<Eigen::Infinity>() > tolerance ||
          std::abs(q_depth - p_depth) > tolerance)
        continue;
      // Prefer the tighter plane; on a tie the box face, which needs no points to rebuild, else the first.
      const bool q_box = q.source.kind == PlaneSource::Kind::box,
                 p_box = p.source.kind == PlaneSource::Kind::box;
      const bool keep_q =
          q_depth < p_depth - kOffsetTie_m || (q_depth <= p_depth + kOffsetTie_m && q_box && !p_box);
      dropped[keep_q ? pi : qi] = 1;
      if (keep_q) break;
    }
  }
  unique.clear();
  for (std::size_t i = 0; i < planes.size(); ++i)
    if (!dropped[i]) unique.push_back(static_cast<int>(i));
}

/// The dual-hull intersection. Returns false (out.problem) when the planes do not bound a region around
/// `centre`; a result it returns true for still has to pass the check.
bool dual_hull_intersection(const Planes& planes, const Eigen::Vector3d& centre, ConvexHull3& hull,
                            HalfspaceIntersection& out) {
  thread_local std::vector<int> unique;
  without_duplicates(planes, centre, kDuplicatePlaneTolerance, unique);
  out.vertices.clear();
  out.vertex_error_m.clear();
  out.face_plane.clear();
  out.volume_m3 = 0.0;
  out.exact = false;
  // Depths of the planes below the centre (metres); the dual point of plane i is n_i / depth_i.
  thread_local std::vector<double> depth;
  thread_local std::vector<Eigen::Vector3d> dual;
  depth.resize(unique.size());
  dual.resize(unique.size());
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
  // The dual hull decides within kDualHullTolerance * scale (1/m) whether a dual point is on a facet: a plane
  // that close to being a face is left out (or in), which moves a primal vertex x (from the centre) by up to
  // |x|^2 times that tolerance, metres; a vertex may see a few such decisions (neighbouring facets merged).
  const auto dual_decisions = [&](const Eigen::Vector3d& x) {
    return kDualDecisionsPerVertex * x.squaredNorm() * kDualHullTolerance * scale;
  };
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
    if (std::abs(det) > kMinTripleDeterminant) {
      const Eigen::Vector3d x = (depth[t[0]] * bc + depth[t[1]] * ca + depth[t[2]] * ab) / det;
      out.vertices.push_back(centre + x);
      // Cramer's rule in the centre's frame: rounding of the depths' weighted sum and of det, amplified by
      // 1 / |det| (three nearly concurrent planes leave the vertex ill-determined along their common line).
      const double dmax = std::max({depth[t[0]], depth[t[1]], depth[t[2]]});
      out.vertex_error_m.push_back(kRoundingPerUlp * kEpsilon * (3.0 * dmax + x.norm()) / std::abs(det) +
                                   dual_decisions(x) + kEpsilon * centre.lpNorm<Eigen::Infinity>());
    } else {
      const Eigen::Vector3d x = hull.normals()[f] / h;
      out.vertices.push_back(centre + x);
      // The dual facet's plane is known to the dual hull's tolerance (1/m): h to within it, so x to within
      // |x| * tolerance / h = |x|^2 * tolerance.
      out.vertex_error_m.push_back(dual_decisions(x) + kEpsilon * centre.lpNorm<Eigen::Infinity>());
    }
  }
  thread_local std::vector<int> vertex_of_facet;
  merge_neighbours(out.vertices, out.vertex_error_m, hull,
                   std::min(kVertexMergeDistance_m, kMergePerDepth / scale), vertex_of_facet);
  // One triangle at each dual point, to start its walk from.
  thread_local std::vector<int> first_triangle;
  first_triangle.assign(unique.size(), -1);
  for (std::size_t f = 0; f < hull.triangles().size(); ++f)
    for (int i : hull.triangles()[f])
      if (first_triangle[static_cast<std::size_t>(i)] < 0)
        first_triangle[static_cast<std::size_t>(i)] = static_cast<int>(f);
  // Each plane's face. Fewer than three distinct vertices means it touches the polytope in an edge or a
  // vertex only: redundant.
  thread_local std::vector<int> distinct;
  std::size_t n_faces = 0;
  for (int i : hull.vertices()) {
    if (out.faces.size() <= n_faces) out.faces.emplace_back();
    std::vector<int>& face = out.faces[n_faces];  // reuses the face's buffer from the last call
    face_around(hull, i, first_triangle[static_cast<std::size_t>(i)], vertex_of_facet, face);
    distinct.assign(face.begin(), face.end());
    std::sort(distinct.begin(), distinct.end());
    if (std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 3) continue;
    ++n_faces;
    const Plane& plane = planes[static_cast<std::size_t>(unique[i])];
    out.volume_m3 += loop_area_m2(plane.n, centre, out.vertices, face) * depth[i] / 3.0;
    out.face_plane.push_back(unique[i]);
  }
  out.faces.resize(n_faces);
  return true;
}

}  // namespace

bool intersect_halfspaces(const Planes& planes, const Eigen::Vector3d& interior, ConvexHull3& hull,
                          HalfspaceIntersection& out, CheckScope scope) {
  out.problem.clear();
  if (!dual_hull_intersection(planes, interior, hull, out)) return false;
  const std::string why = check_intersection(planes, interior, out, scope);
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
