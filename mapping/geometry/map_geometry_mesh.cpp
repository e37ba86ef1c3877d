#include "mapping/geometry/map_geometry_mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "polytope/deepest_point.hpp"

namespace topomap::mapping {

namespace {

constexpr double kMergeDistance = 1e-7;  ///< metres: face corners closer than this are one vertex

using Polygon = std::vector<Eigen::Vector3d>;

/// Keeps the part of `polygon` with n.x <= offset (Sutherland-Hodgman against one plane).
void clip(const Eigen::Vector3d& n, double offset, Polygon& polygon, Polygon& scratch) {
  scratch.clear();
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector3d& p = polygon[k];
    const Eigen::Vector3d& q = polygon[(k + 1) % polygon.size()];
    const double dp = n.dot(p) - offset, dq = n.dot(q) - offset;
    if (dp <= 0.0) scratch.push_back(p);
    if ((dp <= 0.0) != (dq <= 0.0)) scratch.push_back(p + (dp / (dp - dq)) * (q - p));
  }
  polygon.swap(scratch);
}

/// The face of row k: a large square on plane k, clipped by every other row. Rows identical to an
/// earlier row give no face, so duplicated planes are drawn once.
Polygon face_polygon(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b, Eigen::Index k,
                     const Eigen::Vector3d& centre, Polygon& scratch) {
  const Eigen::Vector3d n = A.row(k).transpose();
  const Eigen::Vector3d foot = centre + n * (b(k) - n.dot(centre));
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);  // u x v = n: counter-clockwise from outside
  const double L = kHalfspaceMeshReach;
  Polygon polygon = {foot + L * (-u - v), foot + L * (u - v), foot + L * (u + v), foot + L * (-u + v)};
  for (Eigen::Index j = 0; j < A.rows() && polygon.size() >= 3; ++j) {
    if (j == k) continue;
    const Eigen::Vector3d m = A.row(j).transpose();
    if (j < k && (m - n).norm() < 1e-12 && std::abs(b(j) - b(k)) < 1e-12) return {};
    clip(m, b(j), polygon, scratch);
  }
  return polygon;
}

int vertex_index(std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& p) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if ((vertices[i] - p).norm() < kMergeDistance) return static_cast<int>(i);
  }
  vertices.push_back(p);
  return static_cast<int>(vertices.size()) - 1;
}

}  // namespace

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
  Polygon scratch;
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    const Polygon polygon = face_polygon(A, b, k, mesh.interior, scratch);
    std::vector<int> face;
    for (const Eigen::Vector3d& p : polygon) {
      if ((p - mesh.interior).norm() > 0.5 * kHalfspaceMeshReach) {
        mesh.problem = "unbounded, or larger than " + std::to_string(0.5 * kHalfspaceMeshReach) + " m";
        return mesh;
      }
      const int index = vertex_index(mesh.vertices, p);
      if (face.empty() || (face.back() != index && face.front() != index)) face.push_back(index);
    }
    if (face.size() < 3) continue;
    for (std::size_t t = 1; t + 1 < face.size(); ++t) {
      const Eigen::Vector3d& p0 = mesh.vertices[static_cast<std::size_t>(face[0])];
      const Eigen::Vector3d& p1 = mesh.vertices[static_cast<std::size_t>(face[t])];
      const Eigen::Vector3d& p2 = mesh.vertices[static_cast<std::size_t>(face[t + 1])];
      mesh.volume += (p0 - mesh.interior).dot((p1 - mesh.interior).cross(p2 - mesh.interior)) / 6.0;
    }
    mesh.faces.push_back(std::move(face));
    mesh.face_plane.push_back(static_cast<int>(k));
  }
  mesh.ok = true;
  return mesh;
}

}  // namespace topomap::mapping
