#pragma once
/// \file
/// The free-space volume of a whole map: the volume of the union of its polytopes, where overlapping
/// polytopes count once (summing `volume_m3` counts every overlap twice or more).
///
/// Method (exact decomposition, double-precision arithmetic): polytope i adds the volume of
/// P_i minus (P_0 u ... u P_{i-1}). Subtracting one convex P_j = {h_1, ..., h_m} from a convex piece Q
/// splits Q into the disjoint convex pieces Q n h_1 n ... n h_{k-1} n not(h_k), k = 1..m; a piece whose
/// deepest point (polytope/deepest_point.hpp) is shallower than kUnionPieceDepth is dropped, and only the
/// earlier polytopes whose bounding boxes meet P_i are subtracted. The volume of each final piece is that
/// of its halfspace mesh (mapping/geometry/map_geometry_mesh.hpp). tests/mapping/test_union_volume.cpp checks
/// it against boxes whose union is known by hand and against an independent Monte Carlo count.

#include <cstddef>
#include <vector>

#include "mapping/model/map_polytope.hpp"

namespace topomap::mapping {

/// Pieces thinner than this (metres: the radius of their largest inscribed ball) are left out of the
/// union volume. Each such piece lies within 2 x 1e-6 m of a face, so what it leaves out is at most
/// 2e-6 m x the area of the faces cut, far below the metres the map measures.
constexpr double kUnionPieceDepth = 1e-6;

/// The union volume and what it cost.
struct UnionVolume {
  double volume_m3 = 0.0;             ///< volume of the union, cubic metres
  double sum_m3 = 0.0;                ///< sum of the polytopes' own volumes (overlaps counted each time)
  std::size_t overlapping_pairs = 0;  ///< pairs of polytopes whose intersection has an interior
  std::size_t pieces = 0;             ///< convex pieces measured in the end
};

/// The union volume of `polytopes` (their A_world, b_world, aabb_min/max and volume_m3, world frame).
/// Throws std::runtime_error naming the polytope when a piece's halfspaces cannot be meshed.
UnionVolume union_volume(const std::vector<MapPolytope>& polytopes);

}  // namespace topomap::mapping
