#include "mapping/geometry/map_geometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "polytope/plane_rebuild.hpp"

namespace topomap::mapping {

namespace {

/// Offset of box face f in the anchor frame: n.x <= offset.
double box_face_offset(const MapPolytope& polytope, int face) {
  const int axis = face / 2;
  return face % 2 == 0 ? -polytope.box_min_local(axis) : polytope.box_max_local(axis);
}

const Keyframe& anchor_of(const TopoMap& map, const MapPolytope& polytope) {
  if (polytope.anchor >= map.keyframes.size()) {
    throw std::out_of_range("polytope " + std::to_string(polytope.id) + ": anchor keyframe " +
                            std::to_string(polytope.anchor) + " is not in the map");
  }
  return map.keyframes[polytope.anchor];
}

}  // namespace

const Eigen::Isometry3d& keyframe_pose(const Keyframe& keyframe, PoseSet poses) {
  return poses == PoseSet::odometry ? keyframe.T_world_keyframe_odometry : keyframe.T_world_keyframe;
}

Eigen::Vector3d point_world(const TopoMap& map, const MapPolytope& polytope, const PointRef& ref,
                            PoseSet poses) {
  const std::string where = "polytope " + std::to_string(polytope.id) + ": ";
  if (ref.is_box()) {
    if (ref.index >= polytope.box_points_local.size()) {
      throw std::out_of_range(where + "box point " + std::to_string(ref.index) + " does not exist");
    }
    return keyframe_pose(anchor_of(map, polytope), poses) * polytope.box_points_local[ref.index];
  }
  if (ref.keyframe >= map.keyframes.size()) {
    throw std::out_of_range(where + "keyframe " + std::to_string(ref.keyframe) + " is not in the map");
  }
  const Keyframe& keyframe = map.keyframes[ref.keyframe];
  if (ref.index >= keyframe.points_local.size()) {
    throw std::out_of_range(where + "point " + std::to_string(ref.index) + " of keyframe " +
                            std::to_string(ref.keyframe) + " does not exist");
  }
  return keyframe_pose(keyframe, poses) * keyframe.points_local[ref.index];
}

WorldPlane plane_world(const TopoMap& map, const MapPolytope& polytope, const PlaneRef& plane,
                       PoseSet poses) {
  const Eigen::Isometry3d& T_world_anchor = keyframe_pose(anchor_of(map, polytope), poses);
  const Eigen::Vector3d query_world = T_world_anchor * polytope.query_local;
  // The references placed in the world frame; polytope::rebuild_plane applies the one rule of each kind.
  polytope::PlacedPlaneSource placed;
  placed.kind = plane.kind;
  placed.offset_at_margin = plane.offset_at_margin;
  switch (plane.kind) {
    case PlaneRef::Kind::box:
      placed.normal = T_world_anchor.linear() * polytope::box_face_normal(plane.box_face);
      placed.box_offset =
          box_face_offset(polytope, plane.box_face) + placed.normal.dot(T_world_anchor.translation());
      break;
    case PlaneRef::Kind::facet:
      for (std::size_t k = 0; k < 3; ++k)
        placed.triangle[k] = point_world(map, polytope, plane.normal_refs[k], poses);
      break;
    case PlaneRef::Kind::axis:
      placed.normal = T_world_anchor.linear() * polytope::box_face_normal(plane.box_face);
      break;
    case PlaneRef::Kind::fixed:
      placed.normal = T_world_anchor.linear() * plane.fixed_normal_local;
      break;
    case PlaneRef::Kind::ray:
      break;
  }
  // The offset point, where the rule uses it (map_file_layout.hpp: offset_ref_used).
  const bool uses_through =
      plane.kind == PlaneRef::Kind::ray || (plane.kind != PlaneRef::Kind::box && !plane.offset_at_margin);
  if (uses_through) placed.through = point_world(map, polytope, plane.offset_ref, poses);
  WorldPlane out;
  switch (polytope::rebuild_plane(placed, query_world, polytope.margin, out.normal, out.offset)) {
    case polytope::RebuildStatus::ok:
      break;
    case polytope::RebuildStatus::degenerate_triangle:
      throw std::runtime_error("polytope " + std::to_string(polytope.id) + ": degenerate facet triangle");
    case polytope::RebuildStatus::ray_at_query:
      throw std::runtime_error("polytope " + std::to_string(polytope.id) + ": ray plane point at the query");
  }
  return out;
}

void halfspaces_world(const TopoMap& map, const MapPolytope& polytope, PoseSet poses, Eigen::MatrixX3d& A,
                      Eigen::VectorXd& b) {
  const auto n = static_cast<Eigen::Index>(polytope.planes.size());
  A.resize(n, 3);
  b.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const WorldPlane plane = plane_world(map, polytope, polytope.planes[static_cast<std::size_t>(k)], poses);
    A.row(k) = plane.normal.transpose();
    b(k) = plane.offset;
  }
}

HalfspaceMesh rebuild_polytope(const TopoMap& map, MapPolytope& polytope, PoseSet poses) {
  Eigen::MatrixX3d A;
  Eigen::VectorXd b;
  halfspaces_world(map, polytope, poses, A, b);
  HalfspaceMesh mesh = mesh_of_halfspaces(A, b);
  if (!mesh.ok) throw std::runtime_error("polytope " + std::to_string(polytope.id) + ": " + mesh.problem);
  polytope.A_world = std::move(A);
  polytope.b_world = std::move(b);
  polytope.vertices_world = mesh.vertices;
  polytope.interior_world = mesh.interior;
  polytope.interior_depth = mesh.depth;
  polytope.volume_m3 = mesh.volume;
  polytope.aabb_min = polytope.aabb_max = mesh.vertices.front();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    polytope.aabb_min = polytope.aabb_min.cwiseMin(v);
    polytope.aabb_max = polytope.aabb_max.cwiseMax(v);
  }
  return mesh;
}

bool poses_differ(const TopoMap& map, double translation_m, double rotation_rad) {
  for (const Keyframe& keyframe : map.keyframes) {
    const Eigen::Isometry3d delta = keyframe.T_world_keyframe_odometry.inverse() * keyframe.T_world_keyframe;
    if (delta.translation().norm() > translation_m) return true;
    if (Eigen::AngleAxisd(delta.linear()).angle() > rotation_rad) return true;
  }
  return false;
}

}  // namespace topomap::mapping
