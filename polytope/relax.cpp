#include "polytope/relax.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>

namespace topomap::polytope {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// What relax_planes() keeps per point: how many planes keep it out, counted up to two, and the first two.
struct Cover {
  std::uint8_t count = 0;
  std::int32_t first = -1, second = -1;
};

/// The planes in structure-of-arrays form, so that a point's distances to all of them are one vectorised
/// loop; a dropped plane's offset is +infinity (it keeps nothing out).
struct PlaneArrays {
  std::vector<double> nx, ny, nz, offset, distance;

  void assign(const Planes& planes) {
    const std::size_t m = planes.size();
    nx.resize(m), ny.resize(m), nz.resize(m), offset.resize(m), distance.resize(m);
    for (std::size_t i = 0; i < m; ++i)
      nx[i] = planes[i].n.x(), ny[i] = planes[i].n.y(), nz[i] = planes[i].n.z(), offset[i] = planes[i].offset;
  }

  bool keeps_out(std::int32_t i, double px, double py, double pz, double tolerance) const {
    return i >= 0 && nx[i] * px + ny[i] * py + nz[i] * pz - offset[i] >= -tolerance;
  }

  /// The planes that keep x out (n.x >= offset - tolerance), counted up to two. `hint`'s two planes (the
  /// previous point's, for a scan's neighbouring points mostly the same) are tried first: when both keep x
  /// out, no other plane need be looked at.
  Cover cover_of(const Eigen::Vector3d& x, double tolerance, const Cover& hint = {}) {
    const std::size_t m = nx.size();
    const double px = x.x(), py = x.y(), pz = x.z();
    if (hint.count == 2 && keeps_out(hint.first, px, py, pz, tolerance) &&
        keeps_out(hint.second, px, py, pz, tolerance))
      return hint;
    for (std::size_t i = 0; i < m; ++i) distance[i] = nx[i] * px + ny[i] * py + nz[i] * pz - offset[i];
    Cover c;
    for (std::size_t i = 0; i < m && c.count < 2; ++i) {
      if (distance[i] < -tolerance) continue;
      (c.count == 0 ? c.first : c.second) = static_cast<std::int32_t>(i);
      ++c.count;
    }
    return c;
  }
};

}  // namespace

int relax_planes(Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
                 const std::vector<PointRef>& refs, const std::vector<int>& subset, double tolerance) {
  const std::size_t m = planes.size(), count = subset.size();
  thread_local PlaneArrays arrays;
  arrays.assign(planes);
  // cap[i]: how far plane i may move, the nearest point that it alone keeps out (its offset along n_i).
  thread_local std::vector<double> cap;
  thread_local std::vector<int> cap_point;
  cap.assign(m, kInfinity), cap_point.assign(m, -1);
  // watch[i]: the points kept out by i and by another plane, which must be counted again once i moves.
  thread_local std::vector<std::vector<std::uint32_t>> watch;
  watch.resize(std::max(watch.size(), m));
  for (std::size_t i = 0; i < m; ++i) watch[i].clear();
  thread_local std::vector<Cover> cover;
  cover.resize(count);
  auto bind = [&](std::size_t k) {
    const Cover& c = cover[k];
    const Eigen::Vector3d& x = points_local[static_cast<std::size_t>(subset[k])];
    if (c.count == 1) {
      const double h = planes[c.first].n.dot(x);
      if (h < cap[c.first]) cap[c.first] = h, cap_point[c.first] = subset[k];
    } else if (c.count == 2) {
      watch[c.first].push_back(static_cast<std::uint32_t>(k));
      watch[c.second].push_back(static_cast<std::uint32_t>(k));
    }
  };
  Cover previous;
  for (std::size_t k = 0; k < count; ++k) {
    cover[k] = arrays.cover_of(points_local[static_cast<std::size_t>(subset[k])], tolerance, previous);
    if (cover[k].count == 0) return 0;  // a point inside: not a point-free polytope, nothing is moved
    if (cover[k].count == 2) previous = cover[k];
    bind(k);
  }
  thread_local std::vector<int> order;
  order.resize(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return planes[a].offset < planes[b].offset; });
  int moved = 0;
  for (int j : order) {
    Plane& p = planes[j];
    // A move within the tolerance is rounding (a binding point on the plane, 1e-10 m off it at 1e6 m): it
    // would recount the plane's points on a decision of that size.
    if (p.source.kind == PlaneSource::Kind::box || !(cap[j] > p.offset + tolerance)) continue;
    ++moved;
    p.offset = cap[j];  // +infinity: no point needs the plane, and it is dropped below
    arrays.offset[j] = cap[j];
    if (cap_point[j] >= 0) {
      p.source.offset_ref = refs[static_cast<std::size_t>(cap_point[j])];
      p.source.offset_at_margin = false;
    }
    // The points j kept out with another plane and no longer does: counted again against the planes as they
    // now are. One left is that plane's bound; two are watched by both.
    for (std::uint32_t k : watch[j]) {
      Cover& c = cover[k];
      const Eigen::Vector3d& x = points_local[static_cast<std::size_t>(subset[k])];
      if ((c.first != j && c.second != j) || p.signed_distance(x) >= -tolerance)
        continue;  // watched for another plane since, or still kept out by j
      c = arrays.cover_of(x, tolerance);
      bind(k);
    }
    watch[j].clear();
  }
  erase_dropped(planes);
  return moved;
}

}  // namespace topomap::polytope
