#pragma once
/// \file
/// Moving the convexification's planes back out where other planes already keep their points out.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Moves each plane of a point-free polytope outwards (parallel), nearest first, as far as the nearest point
/// that no other plane keeps out. The paper's convexification pushes each facet's plane behind every star
/// vertex of its cone, also those another facet's plane already keeps out (a pillar's foot pushes the floor
/// up to it, although the planes pushed to the pillar's face keep it out); after it, a plane is needed only
/// for the points it alone keeps out. The points (query frame, metres) stay outside at least one plane
/// throughout: a point that a moved plane no longer keeps out is, by then, outside another one, and that
/// plane can move no further than it. "Outside" is the verification's: n.p >= offset - tolerance (metres).
/// The points are points_local at `subset`: every point, or on dense clouds the nearest point per direction
/// cell (the others, farther in the same directions, are left to the verification).
/// Box planes (PlaneSource::Kind::box) stay where they are and must bound the polytope; a plane that no
/// point needs is dropped. A moved plane passes through its new binding point (source.offset_ref, from
/// `refs`). Returns the number of planes moved or dropped. The result is not reduced and must be verified as
/// any other (docs/algorithm.md, "Relaxation").
int relax_planes(Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
                 const std::vector<PointRef>& refs, const std::vector<int>& subset, double tolerance);

}  // namespace topomap::polytope
