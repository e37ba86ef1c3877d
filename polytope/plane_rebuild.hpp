#pragma once
/// \file
/// Rebuilding a plane from its PlaneSource once its points are placed (after the keyframe poses changed):
/// the one rule shared by the generator's sources and the map's plane references
/// (mapping/geometry/map_geometry.cpp). Depends on Eigen only.

#include <Eigen/Core>
#include <array>

#include "polytope/polytope.hpp"

namespace topomap::polytope {

/// A plane source with the points it refers to placed in one frame (the caller resolves its own references:
/// input and box points here, keyframe points in the map).
struct PlacedPlaneSource {
  PlaneSource::Kind kind = PlaneSource::Kind::box;
  /// box, axis: the box face's outward unit normal; fixed: the fixed unit normal (this frame).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  double box_offset = 0.0;                            ///< box: the face's offset in this frame, metres
  std::array<Eigen::Vector3d, 3> triangle{};          ///< facet: the three points of its triangle
  Eigen::Vector3d through = Eigen::Vector3d::Zero();  ///< facet, axis, ray, fixed: the offset point
  bool offset_at_margin = false;                      ///< offset is n.query + margin instead
};

/// Below this length (metres^2 for a facet's cross product, metres for a ray) no normal can be taken.
constexpr double kMinNormalLength = 1e-12;

enum class RebuildStatus { ok, degenerate_triangle, ray_at_query };

/// {x : n.x <= offset} of `source` (PlaneSource::Kind): a facet's normal is its triangle's, oriented away
/// from `query`; a ray's is along through - query. `margin` (metres) for offset_at_margin. n and offset are
/// set only when the status is ok.
RebuildStatus rebuild_plane(const PlacedPlaneSource& source, const Eigen::Vector3d& query, double margin,
                            Eigen::Vector3d& n, double& offset);

/// Outward unit normal of box face `face` (0..5 = -x,+x,-y,+y,-z,+z) in the box's frame; throws
/// std::out_of_range for another face number.
Eigen::Vector3d box_face_normal(int face);

}  // namespace topomap::polytope
