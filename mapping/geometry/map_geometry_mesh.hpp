#pragma once
/// \file
/// Vertices, faces and volume of a bounded intersection of halfspaces, world frame: the deepest point, then
/// polytope::intersect_halfspaces (the project's one halfspace intersection,
/// polytope/halfspace_intersection.hpp).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace topomap::mapping {

struct HalfspaceMesh {
  bool ok = false;
  std::string problem;  ///< why not ok: empty, unbounded, or larger than kHalfspaceMeshReach
  std::vector<Eigen::Vector3d> vertices;  ///< same frame as the halfspaces
  std::vector<std::vector<int>> faces;    ///< vertex indices, counter-clockwise seen from outside
  std::vector<int> face_plane;            ///< the row of A each face lies on; redundant rows have no face
  Eigen::Vector3d interior = Eigen::Vector3d::Zero();  ///< deepest point
  double depth = 0.0;                                  ///< radius of the largest inscribed ball, metres
  double volume = 0.0;                                 ///< cubic metres
  bool exact = false;  ///< the floating-point intersection failed its check: computed in exact arithmetic
};

/// Vertices further than half this from the deepest point count as unbounded (metres).
constexpr double kHalfspaceMeshReach = 1e4;

/// The polytope {x : A x <= b} (unit normals). Not ok when it has no interior or is unbounded.
HalfspaceMesh mesh_of_halfspaces(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b);

}  // namespace topomap::mapping
