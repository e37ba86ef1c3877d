#pragma once
/// \file
/// Internal to the corridor: fewer planes and more room for a corridor polytope, exactly on its points.
///
/// A paper-mode polytope from polytope::generate has ~24 faces: convexification makes a plane for every
/// star vertex left on the boundary, and a wall of points seen from the seed gives many nearly coplanar
/// faces, each through one point of the wall. Most of those points are excluded by several of the planes,
/// so most planes are not needed: on the benchmark maps ~60 % of them exclude no point that another plane
/// does not exclude as well. Two steps, each keeping every point of the box out:
/// - drop: a plane all of whose excluded points are excluded by another remaining plane is removed
///   (nearest to the seed first: the most confining go first). The polytope only grows.
/// - push: each remaining plane is moved outwards (parallel) up to the nearest point that it alone
///   excludes. The polytope only grows.
/// "Excluded" is the corridor's point-free test: n.p - d >= -1e-9 m for that plane. The box's faces stay in
/// the set (counted only where they are faces), so points beyond the box stay out without being looked at.
/// Growing keeps whatever the polytope held (the seed, the path, the overlap with a neighbour).

#include <Eigen/Core>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/polytope.hpp"

namespace topomap::polytope::detail {

struct ReductionStats {
  int planes_before = 0, planes_after = 0;  ///< faces (after redundancy removal)
  int dropped = 0;                          ///< planes dropped (redundant ones included)
  int pushed = 0;                           ///< planes moved outwards
  double volume_before_m3 = 0.0, volume_after_m3 = 0.0;
};

/// Applies drop and push to `p` (world frame; unit normals; inside `box`; p.query strictly inside) against
/// `points`: every point of the cloud in `box` (closed), none strictly inside p. On success replaces p's
/// A, b, plane_sources, vertices, faces, volume, interior point and depth (the largest inscribed ball) and
/// query depth. Returns false, p unchanged, when nothing changed, when p has more than 58 planes (the
/// bookkeeping holds one bit per plane), or when a point is strictly inside p (not a polytope this
/// applies to).
bool reduce_planes(Polytope& p, const std::vector<Eigen::Vector3d>& points, const Box& box, ConvexHull3& hull,
                   ReductionStats* stats = nullptr);

}  // namespace topomap::polytope::detail
