#pragma once
/// \file
/// Splitting a relaxed plane into planes tangent to an ellipsoid inside the polytope.

#include <Eigen/Core>
#include <vector>

#include "polytope/enlarge.hpp"
#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Replaces planes of a point-free polytope, nearest first, each by the separating planes (enlarge.hpp) of
/// the points it alone keeps out, around `ellipsoid` (inside the polytope): the planes tangent to the grown
/// ellipsoid through the nearest of those points in its metric, until each is cut off. The relaxation and
/// the turning keep one plane for a plane's points; where they lie on two surfaces (a corridor's ceiling
/// and far end: one plane across the corridor), planes that follow the free space's shape keep them out
/// with more room. A split is made when it grows the polytope (bounded by the planes given, among them the
/// six box faces) by more than a 1e-9 fraction of its volume, and gives at most `max_planes` planes. The
/// points (query frame, metres) are points_local at `subset`, and stay outside at least one plane throughout
/// ("outside": n.p >= offset - tolerance); a new plane keeps the query more than `min_offset` (the margin)
/// inside. Returns the number of planes split; 0 when a point of the set is inside or a box face is missing.
/// The result is not reduced and must be verified as any other (docs/algorithm.md, step 7d "Splitting").
int split_planes(Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
                 const std::vector<PointRef>& refs, const std::vector<int>& subset,
                 const Ellipsoid& ellipsoid, double tolerance, double min_offset, std::size_t max_planes);

}  // namespace topomap::polytope
