// Fewer planes for a corridor polytope: drop the planes no point needs alone, push the others out to the
// nearest point they alone keep out (corridor_reduce.hpp).
#include "polytope/corridor_reduce.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "polytope/deepest_point.hpp"
#include "polytope/plane.hpp"
#include "polytope/redundancy.hpp"

namespace topomap::polytope::detail {

namespace {

/// n.p - d >= this (metres): p is not strictly inside by this plane (the corridor's point-free test).
constexpr double kExcluded = -1e-9;
/// One bit per plane in a word per point.
constexpr int kMaxPlanes = 64;

using Mask = std::uint64_t;

/// The planes (world frame) and, per point, which of them exclude it. Points are held coordinate by
/// coordinate, and every pass over them is free of branches, so that the passes vectorise.
struct Work {
  std::vector<Eigen::Vector3d> n;
  std::vector<double> d;
  std::vector<PlaneSource> source;
  Mask pinned = 0;  ///< the box's faces: never dropped or pushed (they keep out every point beyond the box)
  Mask active = 0;
  std::vector<double> x, y, z;
  std::vector<Mask> mask;  ///< per point: planes with n.p - d >= kExcluded (active or not)

  /// Sets bit k of every point's mask where plane k excludes the point.
  void mark(int k) {
    const double nx = n[k].x(), ny = n[k].y(), nz = n[k].z(), dk = d[k];
    const Mask bit = Mask{1} << k;
    for (std::size_t i = 0; i < mask.size(); ++i)
      mask[i] |= nx * x[i] + ny * y[i] + nz * z[i] - dk >= kExcluded ? bit : Mask{0};
  }
  /// Whether some point is excluded by plane k and by no other active plane.
  bool needed(int k) const {
    const Mask bit = Mask{1} << k;
    constexpr std::size_t kBlock = 64;  // branch-free within a block, an exit after each
    for (std::size_t begin = 0; begin < mask.size(); begin += kBlock) {
      const std::size_t end = std::min(mask.size(), begin + kBlock);
      bool any = false;
      for (std::size_t i = begin; i < end; ++i) any |= (mask[i] & active) == bit;
      if (any) return true;
    }
    return false;
  }
  /// Whether every point is excluded by some active plane.
  bool all_excluded() const {
    bool all = true;
    for (std::size_t i = 0; i < mask.size(); ++i) all &= (mask[i] & active) != 0;
    return all;
  }
  /// Moves plane k out to the nearest point it alone excludes (its index in `through`); false when it
  /// cannot move.
  bool push(int k, std::uint32_t& through) {
    const double nx = n[k].x(), ny = n[k].y(), nz = n[k].z();
    const Mask bit = Mask{1} << k;
    constexpr double kNone = std::numeric_limits<double>::infinity();
    double limit = kNone;
    for (std::size_t i = 0; i < mask.size(); ++i)
      limit = std::min(limit, (mask[i] & active) == bit ? nx * x[i] + ny * y[i] + nz * z[i] : kNone);
    if (!(limit > d[k]) || limit == kNone) return false;
    d[k] = limit;
    for (std::size_t i = 0; i < mask.size(); ++i) {
      // A point now inside plane k was excluded by another active plane as well.
      const double v = nx * x[i] + ny * y[i] + nz * z[i];
      const bool out = v - limit >= kExcluded;
      if (v == limit && (mask[i] & active) == bit) through = static_cast<std::uint32_t>(i);
      mask[i] &= out ? ~Mask{0} : ~bit;
    }
    return true;
  }
};

/// Planes of p, then the box's faces p does not have.
void load(const Polytope& p, const Box& box, Work& w) {
  bool box_face[6] = {};
  for (Eigen::Index r = 0; r < p.A.rows(); ++r) {
    const PlaneSource& s = p.plane_sources[static_cast<std::size_t>(r)];
    if (s.kind == PlaneSource::Kind::box) box_face[s.box_face] = true;
    w.n.push_back(p.A.row(r).transpose());
    w.d.push_back(p.b[r]);
    w.source.push_back(s);
  }
  for (int f = 0; f < 6; ++f) {
    if (box_face[f]) continue;
    const int axis = f / 2;
    PlaneSource s;
    s.kind = PlaneSource::Kind::box;
    s.box_face = f;
    w.n.push_back(Eigen::Vector3d::Unit(axis) * (f % 2 ? 1.0 : -1.0));
    w.d.push_back(f % 2 ? box.max[axis] : -box.min[axis]);
    w.source.push_back(s);
  }
}

/// The polytope of the active planes (A, b, sources, vertices, faces, volume), built about p.query.
bool rebuild(const Work& w, ConvexHull3& hull, Polytope& out) {
  const Eigen::Vector3d& centre = out.query;
  Planes planes;
  std::vector<int> index;
  for (int k = 0; k < static_cast<int>(w.n.size()); ++k) {
    if (!(w.active >> k & 1)) continue;
    Plane q;
    q.n = w.n[k];
    q.offset = w.d[k] - w.n[k].dot(centre);
    q.source = w.source[k];
    planes.push_back(q);
    index.push_back(k);
  }
  ReducedPolytope reduced;
  if (!remove_redundant(planes, Eigen::Vector3d::Zero(), hull, reduced)) return false;
  const auto m = static_cast<Eigen::Index>(reduced.kept.size());
  out.A.resize(m, 3);
  out.b.resize(m);
  out.plane_sources.clear();
  for (Eigen::Index r = 0; r < m; ++r) {
    // The kept planes are copies: find each one's row, so that b is the world value the points were
    // tested against, not one rounded through the query frame.
    const Plane& q = reduced.kept[static_cast<std::size_t>(r)];
    int k = -1;
    for (std::size_t t = 0; t < planes.size() && k < 0; ++t)
      if (planes[t].n == q.n && planes[t].offset == q.offset) k = index[t];
    if (k < 0) return false;
    out.A.row(r) = w.n[k].transpose();
    out.b[r] = w.d[k];
    out.plane_sources.push_back(w.source[k]);
  }
  out.vertices.clear();
  for (const Eigen::Vector3d& v : reduced.vertices) out.vertices.push_back(v + centre);
  out.faces = std::move(reduced.faces);  // ordered by the halfspace intersection
  out.volume_m3 = reduced.volume_m3;
  return true;
}

}  // namespace

bool reduce_planes(Polytope& p, const std::vector<Eigen::Vector3d>& points, const Box& box, ConvexHull3& hull,
                   ReductionStats* stats) {
  thread_local Work w;  // buffers kept between calls
  w.n.clear(), w.d.clear(), w.source.clear();
  w.pinned = 0;
  load(p, box, w);
  const int m = static_cast<int>(w.n.size());
  if (m > kMaxPlanes) return false;  // one bit per plane: more planes are left as they are
  for (int k = 0; k < m; ++k)
    if (w.source[static_cast<std::size_t>(k)].kind == PlaneSource::Kind::box) w.pinned |= Mask{1} << k;
  w.active = m == kMaxPlanes ? ~Mask{0} : (Mask{1} << m) - 1;
  const std::size_t n_points = points.size();
  w.x.resize(n_points), w.y.resize(n_points), w.z.resize(n_points);
  for (std::size_t i = 0; i < n_points; ++i)
    w.x[i] = points[i].x(), w.y[i] = points[i].y(), w.z[i] = points[i].z();
  w.mask.assign(n_points, 0);
  for (int k = 0; k < m; ++k) w.mark(k);
  if (!w.all_excluded()) return false;  // a point strictly inside
  // Nearest to the seed first: the planes that confine the polytope most are the first to go.
  std::vector<int> order;
  for (int k = 0; k < m; ++k)
    if (!(w.pinned >> k & 1)) order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return w.d[a] - w.n[a].dot(p.query) < w.d[b] - w.n[b].dot(p.query); });
  ReductionStats local;
  local.planes_before = static_cast<int>(p.plane_count());
  local.volume_before_m3 = p.volume_m3;
  // Dropping a plane only adds to the points the others alone exclude: one pass decides every plane.
  for (const int k : order)
    if (!w.needed(k)) {
      w.active &= ~(Mask{1} << k);
      ++local.dropped;
    }
  for (const int k : order) {
    std::uint32_t through = 0;
    if (!(w.active >> k & 1) || !w.push(k, through)) continue;
    PlaneSource& s = w.source[k];  // same normal, now through point `through`
    s.offset_ref = {PointRef::Kind::input, through};
    s.offset_at_margin = false;
    ++local.pushed;
  }
  if (local.dropped + local.pushed == 0) return false;
  Polytope shape;  // A, b, sources, vertices, faces, volume
  shape.query = p.query;
  if (!rebuild(w, hull, shape)) return false;
  DeepestPointLp lp;
  const DeepestPoint deepest = lp.solve(shape.A, shape.b);
  if (!deepest.solved || !(deepest.depth > 0.0)) return false;
  p.A = std::move(shape.A);
  p.b = std::move(shape.b);
  p.plane_sources = std::move(shape.plane_sources);
  p.vertices = std::move(shape.vertices);
  p.faces = std::move(shape.faces);
  p.volume_m3 = shape.volume_m3;
  p.interior_point = deepest.point;
  p.interior_depth = deepest.depth;
  p.query_depth = std::numeric_limits<double>::infinity();
  for (Eigen::Index r = 0; r < p.b.size(); ++r)
    p.query_depth = std::min(p.query_depth, p.b[r] - p.A.row(r).dot(p.query));
  local.planes_after = static_cast<int>(p.plane_count());
  local.volume_after_m3 = p.volume_m3;
  if (stats) *stats = local;
  return true;
}

}  // namespace topomap::polytope::detail
