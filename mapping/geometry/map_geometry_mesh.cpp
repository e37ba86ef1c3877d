#include "mapping/geometry/map_geometry_mesh.hpp"

#include <cmath>

#include "polytope/deepest_point.hpp"
#include "polytope/halfspace_intersection.hpp"

namespace topomap::mapping {

HalfspaceMesh mesh_of_halfspaces(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b) {
  HalfspaceMesh mesh;
  polytope::DeepestPointLp lp;
  const polytope::DeepestPoint deepest = lp.solve(A, b);
  if (!deepest.solved) {
    mesh.problem = "the halfspaces do not bound a region";
    return mesh;
  }
  if (!(deepest.depth > 0.0)) {
    mesh.problem = "the halfspaces have no common interior (depth " + std::to_string(deepest.depth) + " m)";
    return mesh;
  }
  mesh.interior = deepest.point;
  mesh.depth = deepest.depth;
  // The project's one halfspace intersection (floating point, checked, exact fallback).
  thread_local polytope::HalfspaceIntersection result;
  if (!polytope::intersect_halfspaces(A, b, mesh.interior, result)) {
    mesh.problem = result.problem;
    return mesh;
  }
  for (const Eigen::Vector3d& p : result.vertices) {
    if ((p - mesh.interior).norm() > 0.5 * kHalfspaceMeshReach) {
      mesh.problem = "unbounded, or larger than " + std::to_string(0.5 * kHalfspaceMeshReach) + " m";
      return mesh;
    }
  }
  mesh.vertices = result.vertices;
  mesh.faces = result.faces;
  mesh.face_plane = result.face_plane;
  mesh.volume = result.volume_m3;
  mesh.exact = result.exact;
  mesh.ok = true;
  return mesh;
}

}  // namespace topomap::mapping
