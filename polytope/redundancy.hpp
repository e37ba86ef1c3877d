#pragma once
/// \file
/// Redundancy removal by the dual convex hull about an interior point.

#include <Eigen/Core>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Plane i maps to the dual point n_i / (offset_i - n_i.centre); the planes whose dual points are vertices
/// of the dual hull bound a facet, the others are redundant (duplicates keep one). Each dual facet
/// (w.y = h, |w| = 1) is a polytope vertex centre + w / h. `centre` must be strictly inside.
/// `faces[k]` lists the vertices (unordered) on kept[k]; a plane touching the polytope in fewer than three
/// vertices is dropped as redundant. Returns false when the planes do not bound a 3D polytope around centre.
bool remove_redundant(const Planes& planes, const Eigen::Vector3d& centre, ConvexHull3& hull, Planes& kept,
                      std::vector<Eigen::Vector3d>& vertices, std::vector<std::vector<int>>& faces);

}  // namespace topomap::polytope
