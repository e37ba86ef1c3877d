#pragma once
/// \file
/// The same hull through qhull's reentrant library (for comparison; see HullBackend).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace topomap::polytope {

/// Outward triangles over indices into `points` ("Qt": triangulated output). Returns false when qhull
/// fails (flat input). Keeps qhull's headers inside qhull_hull.cpp.
bool qhull_triangles(const std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& triangles);

}  // namespace topomap::polytope
