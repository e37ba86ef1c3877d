#pragma once
/// \file
/// The same hull through qhull's reentrant library (for comparison; see HullBackend).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "polytope/convex_hull.hpp"

namespace topomap::polytope {

/// Outward triangles over indices into `points` ("Qt": triangulated output). Returns false when qhull
/// fails (flat input). Keeps qhull's headers inside qhull_hull.cpp.
bool qhull_triangles(const std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& triangles);

/// The same as a ConvexHull3 (normals and offsets of qhull's facets, merged where nearly coplanar, so
/// that a degenerate triangle of a merged facet still has its facet's plane). Returns false when qhull
/// fails.
bool qhull_hull(const std::vector<Eigen::Vector3d>& points, ConvexHull3& hull);

}  // namespace topomap::polytope
