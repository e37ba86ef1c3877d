#include "tools/simulate/bvh.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

namespace topomap::simulate {

namespace {

constexpr int kBins = 16;
constexpr int kMaxSahDepth = 40;  // deeper than this, split at the median so that depth stays bounded

struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void grow(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Bounds& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  double half_area() const {
    if (!(hi.x() >= lo.x())) return 0.0;
    const Eigen::Vector3d e = hi - lo;
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }
};

Bounds triangle_bounds(const Triangle& t) {
  Bounds b;
  b.grow(t.a);
  b.grow(t.b);
  b.grow(t.c);
  return b;
}

}  // namespace

Bvh::Bvh(std::vector<Triangle> triangles) {
  const auto n = static_cast<std::uint32_t>(triangles.size());
  std::vector<Eigen::Vector3d> centroids(n);
  for (std::uint32_t i = 0; i < n; ++i)
    centroids[i] = (triangles[i].a + triangles[i].b + triangles[i].c) / 3.0;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  triangles_ = std::move(triangles);
  nodes_.reserve(2 * static_cast<std::size_t>(n) / kLeafSize + 1);
  if (n > 0) build(order, 0, n, centroids, 0);

  std::vector<Triangle> sorted(n);
  for (std::uint32_t i = 0; i < n; ++i) sorted[i] = triangles_[order[i]];
  triangles_ = std::move(sorted);
  normals_.resize(n);
  edges_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Triangle& t = triangles_[i];
    edges_[i] = {t.a, t.b - t.a, t.c - t.a};
    normals_[i] = edges_[i].e1.cross(edges_[i].e2).normalized();
  }
}

std::uint32_t Bvh::build(std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end,
                         const std::vector<Eigen::Vector3d>& centroids, int depth) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Bounds bounds;
  Bounds centre_bounds;
  for (std::uint32_t i = begin; i < end; ++i) {
    bounds.grow(triangle_bounds(triangles_[order[i]]));
    centre_bounds.grow(centroids[order[i]]);
  }
  for (int a = 0; a < 3; ++a) {
    nodes_[index].lo[a] = bounds.lo[a];
    nodes_[index].hi[a] = bounds.hi[a];
  }
  const std::uint32_t count = end - begin;
  if (count <= static_cast<std::uint32_t>(kLeafSize)) {
    nodes_[index].first_or_right = begin;
    nodes_[index].count = static_cast<std::uint16_t>(count);
    return index;
  }
  int axis = 0;
  const Eigen::Vector3d extent = centre_bounds.hi - centre_bounds.lo;
  extent.maxCoeff(&axis);
  std::uint32_t mid = begin + count / 2;
  if (depth < kMaxSahDepth && extent[axis] > 1e-12)
    mid = sah_split(order, begin, end, centroids, axis, centre_bounds.lo[axis], extent[axis]);
  if (mid == begin || mid == end || depth >= kMaxSahDepth || extent[axis] <= 1e-12) {
    mid = begin + count / 2;
    std::nth_element(
        order.begin() + begin, order.begin() + mid, order.begin() + end,
        [&](std::uint32_t x, std::uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
  }
  nodes_[index].axis = static_cast<std::uint16_t>(axis);
  build(order, begin, mid, centroids, depth + 1);
  const std::uint32_t right = build(order, mid, end, centroids, depth + 1);
  nodes_[index].first_or_right = right;
  return index;
}

std::uint32_t Bvh::sah_split(std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end,
                             const std::vector<Eigen::Vector3d>& centroids, int axis, double lo,
                             double extent) {
  const double scale = kBins / extent;
  const auto bin_of = [&](std::uint32_t t) {
    return std::min(kBins - 1, static_cast<int>((centroids[t][axis] - lo) * scale));
  };
  std::array<Bounds, kBins> bin_bounds;
  std::array<std::uint32_t, kBins> bin_count{};
  for (std::uint32_t i = begin; i < end; ++i) {
    const int b = bin_of(order[i]);
    bin_bounds[b].grow(triangle_bounds(triangles_[order[i]]));
    ++bin_count[b];
  }
  // Cost of splitting after bin k: area-weighted triangle counts of both sides.
  std::array<double, kBins - 1> right_cost{};
  Bounds acc;
  std::uint32_t n = 0;
  for (int k = kBins - 1; k > 0; --k) {
    acc.grow(bin_bounds[k]);
    n += bin_count[k];
    right_cost[k - 1] = acc.half_area() * n;
  }
  acc = Bounds();
  n = 0;
  double best = std::numeric_limits<double>::infinity();
  int best_k = -1;
  for (int k = 0; k < kBins - 1; ++k) {
    acc.grow(bin_bounds[k]);
    n += bin_count[k];
    const double cost = acc.half_area() * n + right_cost[k];
    if (n > 0 && n < end - begin && cost < best) {
      best = cost;
      best_k = k;
    }
  }
  if (best_k < 0) return begin;
  const auto split = std::partition(order.begin() + begin, order.begin() + end,
                                    [&](std::uint32_t t) { return bin_of(t) <= best_k; });
  return static_cast<std::uint32_t>(split - order.begin());
}

}  // namespace topomap::simulate
