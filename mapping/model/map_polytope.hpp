#pragma once
/// \file
/// A polytope of the map, stored as references into keyframe-local clouds so that it can be rebuilt
/// after any change of keyframe poses, plus the geometry derived from them (world frame).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "mapping/model/keyframe.hpp"
#include "polytope/polytope.hpp"

namespace topomap::mapping {

/// A point the polytope draws on: point `index` of keyframe `keyframe`'s points_local, or, when
/// `keyframe == kBoxPoint`, virtual point `index` of the polytope's own box (anchor frame).
struct PointRef {
  static constexpr KeyframeId kBoxPoint = 0xFFFFFFFFu;
  KeyframeId keyframe = 0;
  std::uint32_t index = 0;
  bool is_box() const { return keyframe == kBoxPoint; }
  bool operator==(const PointRef& o) const { return keyframe == o.keyframe && index == o.index; }
};

/// How one plane is rebuilt from points: polytope::PlaneSource with map-wide references (the same kinds;
/// polytope::rebuild_plane applies the rule, see mapping/geometry/map_geometry.cpp).
struct PlaneRef {
  /// box: face `box_face` of the anchor's box (0..5 = -x,+x,-y,+y,-z,+z); facet: normal of the triangle
  /// normal_refs, oriented away from the query, through offset_ref; axis: normal along box face
  /// `box_face`'s outward axis (anchor frame), through offset_ref; ray: normal along offset_ref - query,
  /// through offset_ref; fixed: normal fixed_normal_local (anchor frame; large mode), through offset_ref.
  using Kind = polytope::PlaneSource::Kind;
  Kind kind = Kind::box;
  int box_face = 0;
  std::array<PointRef, 3> normal_refs{};
  PointRef offset_ref{};
  bool offset_at_margin = false;  ///< offset is n.query + margin instead of through offset_ref
  Eigen::Vector3d fixed_normal_local = Eigen::Vector3d::Zero();  ///< for Kind::fixed: unit, anchor frame
};

using PolytopeId = std::uint32_t;

struct MapPolytope {
  PolytopeId id = 0;
  KeyframeId anchor = 0;  ///< the keyframe whose frame the polytope was generated in
  Eigen::Vector3d query_local = Eigen::Vector3d::Zero();  ///< sensor position, anchor frame
  Eigen::Vector3d box_min_local = Eigen::Vector3d::Zero(), box_max_local = Eigen::Vector3d::Zero();
  double margin = 0.0;                            ///< metres
  std::vector<Eigen::Vector3d> box_points_local;  ///< the box virtual points, anchor frame
  std::vector<KeyframeId> source_keyframes;       ///< keyframes whose points went into generation
  std::vector<PointRef> star_vertices;            ///< the point-free star-convex polytope's vertices
  std::vector<PlaneRef> planes;                   ///< one per row of A_world

  // Derived from the references and the current keyframe poses (world frame, metres).
  Eigen::MatrixX3d A_world;  ///< unit normals
  Eigen::VectorXd b_world;
  std::vector<Eigen::Vector3d> vertices_world;
  Eigen::Vector3d interior_world = Eigen::Vector3d::Zero();  ///< a deepest interior point
  double interior_depth = 0.0;                               ///< metres
  double volume_m3 = 0.0;
  Eigen::Vector3d aabb_min = Eigen::Vector3d::Zero(),
                  aabb_max = Eigen::Vector3d::Zero();  ///< of the vertices

  /// a.x <= b + tolerance for every plane (world frame).
  bool contains(const Eigen::Vector3d& x_world, double tolerance = 0.0) const {
    return ((A_world * x_world - b_world).array() <= tolerance).all();
  }
};

}  // namespace topomap::mapping
