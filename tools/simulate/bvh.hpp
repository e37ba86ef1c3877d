#pragma once
/// \file
/// Nearest-hit ray casting against a triangle mesh through a bounding volume hierarchy.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "tools/simulate/patches.hpp"

namespace topomap::simulate {

/// The first surface along a ray.
struct Hit {
  double distance = 0.0;       ///< along the unit direction, metres
  std::uint32_t triangle = 0;  ///< index into Bvh::triangle()
};

/// A binned surface-area-heuristic BVH over triangles (axis-aligned boxes, at most `kLeafSize` triangles a
/// leaf). Immutable after construction and safe to query from several threads at once.
class Bvh {
 public:
  static constexpr int kLeafSize = 4;

  explicit Bvh(std::vector<Triangle> triangles);

  /// Nearest hit of the ray origin + t * direction for t in (0, max_distance]; `direction` must be unit
  /// length for `Hit::distance` to be metres. Same frame as the triangles.
  std::optional<Hit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                               double max_distance) const;

  /// The same answer by testing every triangle: the reference the hierarchy is tested against.
  std::optional<Hit> intersect_brute_force(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                           double max_distance) const;

  std::size_t size() const { return triangles_.size(); }
  const Triangle& triangle(std::size_t i) const { return triangles_[i]; }
  /// Unit normal of triangle i (right-handed from a, b, c).
  const Eigen::Vector3d& normal(std::size_t i) const { return normals_[i]; }
  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    double lo[3];
    double hi[3];
    std::uint32_t first_or_right = 0;  ///< leaf: first triangle; inner: right child (left is the next node)
    std::uint16_t count = 0;           ///< triangles in a leaf, 0 for an inner node
    std::uint16_t axis = 0;            ///< split axis of an inner node
  };
  /// Triangle in the form the intersection test wants: a vertex and the two edges from it.
  struct Edges {
    Eigen::Vector3d v0, e1, e2;
  };

  /// Builds the subtree of order[begin, end) and returns its node index.
  std::uint32_t build(std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end,
                      const std::vector<Eigen::Vector3d>& centroids, int depth);
  /// Partitions order[begin, end) at the binned SAH's best plane on `axis`; returns the split position
  /// (begin when no plane separates the triangles).
  std::uint32_t sah_split(std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end,
                          const std::vector<Eigen::Vector3d>& centroids, int axis, double lo, double extent);
  bool hit_triangle(const Edges& tri, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                    double& best) const;

  std::vector<Triangle> triangles_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<Edges> edges_;
  std::vector<Node> nodes_;
};

}  // namespace topomap::simulate
