#pragma once
/// \file
/// Cheap removal of points that cannot be hull vertices, before the full hull.

#include <Eigen/Core>
#include <vector>

#include "polytope/convex_hull.hpp"

namespace topomap::polytope {

/// Fills `keep` with the indices of the points that may be vertices of their hull: every point except
/// those more than `tolerance` inside the hull of a sample (the farthest point from the origin in each
/// cell of a cube map of directions). Each test walks to the sample hull's facet in the point's
/// direction, so the origin must be strictly inside the hull of all points; otherwise, or for small
/// inputs, every index is kept.
void hull_candidates(const std::vector<Eigen::Vector3d>& points, double tolerance, ConvexHull3& scratch,
                     std::vector<int>& keep);

}  // namespace topomap::polytope
