#pragma once
/// \file
/// A polytope's geometry rebuilt from its references under a chosen set of keyframe poses: world-frame
/// points, planes and halfspaces (the mesh of the halfspaces is in map_geometry_mesh.hpp).

#include <Eigen/Geometry>

#include "mapping/geometry/map_geometry_mesh.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// Which keyframe poses place the map: the odometry's (before any loop closure) or the optimised ones.
enum class PoseSet { optimised, odometry };

/// T_world_keyframe of `keyframe` in `poses`.
const Eigen::Isometry3d& keyframe_pose(const Keyframe& keyframe, PoseSet poses);

/// World position of `ref` (a keyframe point, or a box point of `polytope` in its anchor frame).
/// Throws std::out_of_range naming the reference when it points outside the map.
Eigen::Vector3d point_world(const TopoMap& map, const MapPolytope& polytope, const PointRef& ref,
                            PoseSet poses);

/// {x : normal.x <= offset}, world frame, unit normal, metres.
struct WorldPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  double offset = 0.0;
};

/// The plane `plane` rebuilt from its points (see PlaneRef::Kind). The query is the polytope's
/// query_local placed by the anchor's pose. Throws std::runtime_error for a degenerate facet triangle or
/// a ray reference at the query.
WorldPlane plane_world(const TopoMap& map, const MapPolytope& polytope, const PlaneRef& plane, PoseSet poses);

/// All planes of `polytope` as rows of A (unit normals) and b, world frame.
void halfspaces_world(const TopoMap& map, const MapPolytope& polytope, PoseSet poses, Eigen::MatrixX3d& A,
                      Eigen::VectorXd& b);

/// Recomputes the derived fields of `polytope` (A_world, b_world, vertices_world, interior_world,
/// interior_depth, volume_m3, aabb_min/max) from its references under `poses`, and returns its mesh.
/// Throws std::runtime_error naming the polytope when the rebuilt halfspaces are empty or unbounded, or a
/// plane cannot be rebuilt; `polytope` is then unchanged.
HalfspaceMesh rebuild_polytope(const TopoMap& map, MapPolytope& polytope, PoseSet poses);

/// True when some keyframe's odometry pose differs from its optimised pose by more than
/// `translation_m` metres or `rotation_rad` radians.
bool poses_differ(const TopoMap& map, double translation_m = 1e-6, double rotation_rad = 1e-9);

}  // namespace topomap::mapping
