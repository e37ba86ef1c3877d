#pragma once
/// \file
/// The paper's convexification of the star-convex polytope (its Alg. 1, in 3D).

#include <Eigen/Core>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Hull H of the star vertices (query frame, query strictly inside); each facet's plane is pushed
/// towards the query to the star vertex, inside that facet's cone (apex: the query), lying furthest
/// behind it. Vertices on a cone boundary count for every cone they touch. Coplanar facets give
/// duplicate planes; the redundancy removal merges them. Throws std::logic_error when the query is not
/// strictly inside H (the box virtual points make that impossible for valid input).
Planes convexify(const std::vector<Eigen::Vector3d>& star_local, const std::vector<PointRef>& star_refs,
                 double tolerance, ConvexHull3& hull);

}  // namespace topomap::polytope
