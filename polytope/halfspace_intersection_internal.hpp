#pragma once
/// \file
/// The parts of the halfspace intersection (halfspace_intersection.hpp) that the polytope module calls
/// with its own buffers, and the exact fallback (the one file of the product that includes CGAL).

#include "polytope/convex_hull.hpp"
#include "polytope/halfspace_intersection.hpp"

namespace topomap::polytope {

/// intersect_halfspaces with the caller's hull buffer (generate() counts the hulls qhull computed).
bool intersect_halfspaces(const Planes& planes, const Eigen::Vector3d& interior, ConvexHull3& hull,
                          HalfspaceIntersection& out, CheckScope scope = CheckScope::kEveryPlane);

/// The intersection in exact arithmetic (CGAL's halfspace_intersection_3 with an exact kernel), rounded to
/// double at the end; `interior` must be strictly inside every plane (checked exactly). Faces are matched to
/// the input planes exactly (the first of exactly equal planes). Returns false with out.problem otherwise.
bool exact_halfspace_intersection(const Planes& planes, const Eigen::Vector3d& interior,
                                  HalfspaceIntersection& out);

}  // namespace topomap::polytope
