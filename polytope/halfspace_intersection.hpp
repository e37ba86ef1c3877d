#pragma once
/// \file
/// The project's one intersection of halfspaces {x : n_i.x <= offset_i}: vertices, ordered faces, volume and
/// which planes bound it. A dual convex hull in floating point, checked; when the check fails, recomputed in
/// exact arithmetic (CGAL, halfspace_intersection_exact.cpp). Used by the redundancy removal of generate(),
/// by the corridor, and by mapping/ (the map's meshes and the union volume). Depends on Eigen only.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Planes whose normals differ by at most this in every component (dimensionless, unit normals) and whose
/// depths below the interior point differ by at most this in metres are one plane (the tighter is kept); the
/// check allows the dropped one to be crossed by this x (1 + the vertex's L1 distance from the interior, m).
constexpr double kDuplicatePlaneTolerance = 1e-9;
/// Vertices closer than this in every coordinate (metres) are one vertex (a vertex where more than three
/// planes meet is found once per triple); for polytopes thinner than ~1e-5 m, kMergePerDepth times the
/// smallest depth of a plane below the interior point instead.
constexpr double kVertexMergeDistance_m = 1e-9;
constexpr double kMergePerDepth = 1e-4;
/// The check of a floating-point result: a vertex may be outside a plane, or off its face's plane, by at most
/// check_tolerance_m (kCheckFloor_m exceeds the merge distance across a cube's diagonal).
constexpr double kCheckFloor_m = 2e-9;
constexpr double kCheckPerMetre = 1e-10;  ///< per metre of the farthest vertex's distance from the interior
constexpr double kCheckPerDepth = 1e-3;   ///< at most this times the smallest depth of a plane (thin slabs)
/// A vertex farther than this from the interior point (metres), or not finite, fails the check.
constexpr double kCheckReach_m = 1e8;

/// min(kCheckFloor_m + kCheckPerMetre * reach_m, kCheckPerDepth * min_depth_m), metres: `reach_m` is the
/// farthest vertex's distance from the interior point, `min_depth_m` the smallest offset - n.interior.
inline double check_tolerance_m(double reach_m, double min_depth_m) {
  const double by_reach = kCheckFloor_m + kCheckPerMetre * reach_m, by_depth = kCheckPerDepth * min_depth_m;
  return by_reach < by_depth ? by_reach : by_depth;
}

struct HalfspaceIntersection {
  std::vector<Eigen::Vector3d> vertices;  ///< same frame as the planes
  /// Per vertex, a bound on its floating-point error (metres, any direction): large where three nearly
  /// concurrent planes meet. The check allows it on top of its tolerance; empty or 0 for exact results.
  std::vector<double> vertex_error_m;
  std::vector<std::vector<int>> faces;  ///< vertex indices, counter-clockwise seen from outside
  std::vector<int> face_plane;          ///< the input plane each face lies on; redundant planes have none
  double volume_m3 = 0.0;
  bool exact = false;   ///< the floating-point result failed its check: computed by the exact fallback
  std::string problem;  ///< why intersect_halfspaces returned false
};

/// Intersects `planes` (unit normals, any frame) around `interior`, which must be strictly inside every
/// plane. A plane that touches the intersection in an edge or a vertex only is redundant; of planes equal
/// within kDuplicatePlaneTolerance one face is kept (the tighter; on a tie a box face, else the first).
/// Returns false, with out.problem, when the planes do not bound a region around `interior`.
bool intersect_halfspaces(const Planes& planes, const Eigen::Vector3d& interior, HalfspaceIntersection& out);

/// The same for {x : A x <= b} (rows of A unit normals): face_plane indexes the rows.
bool intersect_halfspaces(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b,
                          const Eigen::Vector3d& interior, HalfspaceIntersection& out);

/// Which dropped (redundant) planes the check holds the result to.
enum class CheckScope {
  kEveryPlane,  ///< all of them: the result is the intersection of every input plane (the default)
  /// Only those without points (box faces, and planes given without a source): for a caller that verifies
  /// every point against the kept planes afterwards (generate()'s verify-and-repair), so that a plane
  /// dropped by rounding cannot let a point in, and the result describes exactly the planes it keeps.
  kKeptAndBoxPlanes,
};

/// The check every floating-point result passes before it is returned (the exact fallback runs otherwise):
/// every vertex inside every plane in `scope` (faces' planes always) and every face's vertices on its plane
/// (within the kCheck* tolerance plus the vertex's own error bound, result.vertex_error_m, for vertices where
/// nearly concurrent planes meet), every edge shared by exactly two faces in opposite directions, V - E + F =
/// 2, volume > 0. Returns an empty string when it holds, else what failed.
std::string check_intersection(const Planes& planes, const Eigen::Vector3d& interior,
                               const HalfspaceIntersection& result,
                               CheckScope scope = CheckScope::kEveryPlane);

/// How many intersections (in this process, all threads) failed the check and were computed exactly.
std::size_t exact_fallback_count();

}  // namespace topomap::polytope
