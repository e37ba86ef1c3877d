#pragma once
/// \file
/// Redundancy removal: the non-redundant planes of a polytope with its vertices and faces, from the shared
/// halfspace intersection (halfspace_intersection.hpp), in the form the generator's stages use.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/halfspace_intersection.hpp"
#include "polytope/plane.hpp"

namespace topomap::polytope {

/// A polytope reduced to the planes that bound one of its faces, in the frame of the planes it came from.
struct ReducedPolytope {
  Planes kept;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;  ///< per kept[k], its vertices counter-clockwise seen from outside
  double volume_m3 = 0.0;
};

/// The planes of `planes` that bound a face of their intersection around `centre` (strictly inside), with
/// their vertices, ordered faces and volume, in `out`. A plane touching the polytope in an edge or a vertex
/// only is redundant; of duplicates one is kept (halfspace_intersection.hpp). `hull` holds the dual hull
/// (from_qhull() tells whether qhull computed it). `scope`: which dropped planes the intersection's check
/// covers (halfspace_intersection.hpp). Returns false when the planes do not bound a 3D polytope around
/// centre, and then says why in `why` when given.
bool remove_redundant(const Planes& planes, const Eigen::Vector3d& centre, ConvexHull3& hull,
                      ReducedPolytope& out, CheckScope scope = CheckScope::kEveryPlane,
                      std::string* why = nullptr);

}  // namespace topomap::polytope
