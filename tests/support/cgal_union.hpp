#pragma once
/// \file
/// CGAL's union volume of a map's polytopes, the reference mapping::union_volume is compared with (the
/// union-volume test and bench_union_volume). Not in the product: exact corefinement is two orders of
/// magnitude slower than the product's decomposition, and gives up on some real maps
/// (docs/benchmarks.md, "Union free-space volume").

#include <vector>

#include "mapping/model/map_polytope.hpp"

namespace topomap::testing {

/// Each polytope's mesh (mapping::mesh_of_halfspaces: its floating-point vertices, taken exactly, faces
/// fanned into triangles) joined to the union so far by CGAL's exact corefinement
/// (Polygon_mesh_processing::corefine_and_compute_union, exact-constructions kernel); the union's volume,
/// summed exactly, in cubic metres. Throws std::runtime_error naming the polytope when its mesh cannot be
/// made or CGAL refuses the union; CGAL's own exceptions pass through.
double cgal_union_volume_m3(const std::vector<mapping::MapPolytope>& polytopes);

}  // namespace topomap::testing
