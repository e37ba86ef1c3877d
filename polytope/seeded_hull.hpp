#pragma once
/// \file
/// The convex hull of many points, grown from the hull of a small sample of them.

#include <Eigen/Core>
#include <vector>

#include "polytope/convex_hull.hpp"

namespace topomap::polytope {

/// Computes `hull` over `points` (indices into `points`), the origin strictly inside. The sample is the
/// farthest point from the origin in each cell of a cube map of directions; its hull, computed in `scratch`,
/// is the seed: a point more than `tolerance` inside it cannot be a vertex and is never looked at again,
/// every other point starts on the seed facet in its direction (found by walking from the facet hit by its
/// cell's centre). Small inputs, or a seed the origin is not inside, get a plain `hull.compute`. The result
/// is checked (ConvexHull3::valid_around_origin); when that fails (nearly coplanar points, or the origin
/// not inside) qhull, which merges nearly coplanar facets, computes it instead (hull.from_qhull()).
/// Returns false when there is no 3D hull.
bool seeded_hull(const std::vector<Eigen::Vector3d>& points, double tolerance, ConvexHull3& scratch,
                 ConvexHull3& hull);

}  // namespace topomap::polytope
