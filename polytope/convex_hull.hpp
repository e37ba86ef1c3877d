#pragma once
/// \file
/// Three-dimensional quickhull in double precision with an absolute tolerance.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <utility>
#include <vector>

namespace topomap::polytope {

/// Convex hull of a point set, as outward triangles over indices into that set. A point within
/// `tolerance` (absolute distance, same unit as the points) of a facet counts as on or inside it, so
/// such points never become vertices. Reusing one object avoids reallocating its buffers.
class ConvexHull3 {
 public:
  /// Returns false when the points are all within tolerance of a plane (no 3D hull).
  bool compute(const std::vector<Eigen::Vector3d>& points, double tolerance);
  /// The hull of `points` grown from `seed`, a hull computed on the subset `seed_points` (seed index i is
  /// points[seed_points[i]]): `outside` lists (point, seed triangle it may lie above); every point of
  /// `points` not listed must lie within `tolerance` inside the seed hull. Seeding skips the early
  /// quickhull steps, where every added point re-sorts most of the others.
  void extend(const std::vector<Eigen::Vector3d>& points, const ConvexHull3& seed,
              const std::vector<int>& seed_points, const std::vector<std::pair<int, int>>& outside,
              double tolerance);

  /// Takes a hull computed elsewhere (qhull): outward triangles over indices into `points` with their unit
  /// normals and offsets. Returns false unless the triangles close up (each edge shared by two).
  bool adopt(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles,
             const std::vector<Eigen::Vector3d>& normals, const std::vector<double>& offsets);
  /// Whether the hull can be trusted around the origin: no point was left out, every facet's plane agrees
  /// with its triangle's orientation, goes through its vertices within `slack` and has the origin more than
  /// `tolerance` behind it, and every edge is convex within `slack` (the far vertex of each neighbour at
  /// most that far above).
  /// Nearly coplanar input can break the quickhull's tolerance decisions (a facet folded over its
  /// neighbour); this finds out when it does, in time linear in the facets. It is a local test: small
  /// concavities it lets pass can add up over a large flat region (docs/algorithm.md).
  bool valid_around_origin(const std::vector<Eigen::Vector3d>& points, double tolerance, double slack) const;

  /// Whether the last result was adopted from qhull.
  bool from_qhull() const { return adopted_; }

  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  /// Unit outward normal and offset (n.x = offset) of each triangle.
  const std::vector<Eigen::Vector3d>& normals() const { return normals_; }
  const std::vector<double>& offsets() const { return offsets_; }
  /// Indices of the points that are hull vertices, ascending.
  const std::vector<int>& vertices() const { return vertices_; }
  /// Per triangle, the triangles across its edges v0v1, v1v2, v2v0.
  const std::vector<std::array<int, 3>>& neighbors() const { return neighbors_; }
  /// Per triangle, v0 x v1, v1 x v2, v2 x v0: normals of its cone's side planes through the origin, pointing
  /// into the cone (not unit).
  const std::vector<std::array<Eigen::Vector3d, 3>>& edge_normals() const { return edge_normals_; }
  /// The triangle whose cone from the origin contains `direction` (the origin must be strictly inside the
  /// hull), found by walking across edges from triangle `start`; a full scan if the walk stalls.
  int locate(const Eigen::Vector3d& direction, int start) const;
  /// Eye points that could not be added because their visible region was not a disk (left out).
  int skipped_points() const { return skipped_; }

 private:
  struct Face {
    std::array<int, 3> v;
    std::array<int, 3> nbr;  ///< nbr[k] is across edge v[k] -> v[(k+1)%3]
    Eigen::Vector3d n;
    double offset;
    int head;      ///< first outside point (linked through next_)
    int furthest;  ///< outside point of largest distance
    double furthest_distance;
    bool alive;
    bool visible;
  };

  void reset(std::size_t n_points);
  /// Adds eyes until no face has outside points, then fills the results.
  void expand(const std::vector<Eigen::Vector3d>& points, double tolerance);
  bool initial_simplex(const std::vector<Eigen::Vector3d>& p, double tol);
  int add_face(int a, int b, int c, const std::vector<Eigen::Vector3d>& p);
  void assign(int point, int face, double distance);
  void horizon(int face, int from_edge, const Eigen::Vector3d& eye, double tol);
  /// Adds the furthest outside point of face `start`; false when its visible region is not a disk.
  bool add_point(int start, const std::vector<Eigen::Vector3d>& p, double tol);
  void collect(std::size_t n_points);
  /// is_vertex_ and vertices_ from triangles_.
  void collect_vertices(std::size_t n_points);
  void fill_edge_normals(const std::vector<Eigen::Vector3d>& points);

  std::vector<Face> faces_;
  std::vector<int> next_;
  std::vector<int> pending_;
  std::vector<int> visible_;
  std::vector<std::pair<int, int>> horizon_;  ///< (face, edge) of the visible side, in order
  std::vector<int> new_faces_;
  std::vector<int> free_faces_;                    ///< slots of deleted faces, reused by add_face
  std::vector<std::array<double, 4>> new_planes_;  ///< n and offset of new_faces_
  std::vector<int> orphans_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<std::array<int, 3>> neighbors_;
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normals_;
  std::vector<int> alive_index_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<double> offsets_;
  std::vector<int> vertices_;
  std::vector<char> is_vertex_;
  int skipped_ = 0;
  bool adopted_ = false;
};

}  // namespace topomap::polytope
