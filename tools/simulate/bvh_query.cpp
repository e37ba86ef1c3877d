// Ray queries of the BVH: nearest hit by ordered front-to-back traversal, and the brute-force reference.
#include <algorithm>

#include "tools/simulate/bvh.hpp"

namespace topomap::simulate {

namespace {
constexpr int kStackSize = 128;  // the build bounds the depth to well below this
constexpr double kMinDistance = 1e-9;
}  // namespace

bool Bvh::hit_triangle(const Edges& tri, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double& best) const {
  // Moller-Trumbore: solve origin + t d = v0 + u e1 + v e2 by Cramer's rule.
  const Eigen::Vector3d p = direction.cross(tri.e2);
  const double det = tri.e1.dot(p);
  if (std::abs(det) < 1e-14) return false;
  const double inv_det = 1.0 / det;
  const Eigen::Vector3d s = origin - tri.v0;
  const double u = s.dot(p) * inv_det;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(tri.e1);
  const double v = direction.dot(q) * inv_det;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = tri.e2.dot(q) * inv_det;
  if (t <= kMinDistance || t >= best) return false;
  best = t;
  return true;
}

std::optional<Hit> Bvh::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                  double max_distance) const {
  if (nodes_.empty()) return std::nullopt;
  const Eigen::Vector3d inv = direction.cwiseInverse();
  double best = max_distance;
  std::int64_t best_triangle = -1;
  std::uint32_t stack[kStackSize];
  int top = 0;
  std::uint32_t current = 0;
  while (true) {
    const Node& node = nodes_[current];
    double near = 0.0;
    double far = best;
    for (int a = 0; a < 3; ++a) {
      double t0 = (node.lo[a] - origin[a]) * inv[a];
      double t1 = (node.hi[a] - origin[a]) * inv[a];
      if (t0 > t1) std::swap(t0, t1);
      near = std::max(near, t0);
      far = std::min(far, t1);
    }
    if (near <= far) {
      if (node.count > 0) {
        for (std::uint32_t i = node.first_or_right; i < node.first_or_right + node.count; ++i) {
          if (hit_triangle(edges_[i], origin, direction, best)) best_triangle = i;
        }
      } else {
        std::uint32_t first = current + 1;
        std::uint32_t second = node.first_or_right;
        if (direction[node.axis] < 0.0) std::swap(first, second);
        stack[top++] = second;
        current = first;
        continue;
      }
    }
    if (top == 0) break;
    current = stack[--top];
  }
  if (best_triangle < 0) return std::nullopt;
  return Hit{best, static_cast<std::uint32_t>(best_triangle)};
}

std::optional<Hit> Bvh::intersect_brute_force(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                              double max_distance) const {
  double best = max_distance;
  std::int64_t best_triangle = -1;
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    if (hit_triangle(edges_[i], origin, direction, best)) best_triangle = static_cast<std::int64_t>(i);
  }
  if (best_triangle < 0) return std::nullopt;
  return Hit{best, static_cast<std::uint32_t>(best_triangle)};
}

}  // namespace topomap::simulate
