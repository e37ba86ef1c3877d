#pragma once
/// \file
/// Free-space connectivity: two polytopes are connected when they overlap with positive depth.

#include <cstddef>

#include "mapping/model/topo_map.hpp"
#include "polytope/deepest_point.hpp"

namespace topomap::mapping {

/// Deepest point of the intersection of two polytopes (world frame): the LP
/// max s s.t. A_i x + s <= b_i, A_j x + s <= b_j. Depth <= 0 means no common interior.
polytope::DeepestPoint overlap(const MapPolytope& p, const MapPolytope& q, polytope::DeepestPointLp& lp);

/// True when the polytopes' bounding boxes (aabb_min/max) overlap by at least 2 * min_depth on every
/// axis: a ball of radius min_depth in both polytopes lies in both boxes, so otherwise there is no edge.
bool boxes_may_overlap(const MapPolytope& p, const MapPolytope& q, double min_depth);

struct ConnectivityStats {
  std::size_t box_pairs = 0;    ///< pairs that passed the bounding-box prefilter (one LP each)
  std::size_t edges = 0;        ///< pairs with depth > min_depth
  std::size_t lp_failures = 0;  ///< LPs that did not solve (unbounded input); such pairs get no edge
};

/// Rebuilds map.edges: one edge (i < j, sorted by i then j) for every pair of polytopes that overlap with
/// depth > min_depth (metres, >= 0). Candidate pairs come from a sort-and-sweep over the boxes along x.
ConnectivityStats update_connectivity(TopoMap& map, double min_depth);

/// The same after some polytopes changed: only the pairs with at least one polytope marked in `changed`
/// (indexed as map.polytopes: moved, added or regenerated since its pairs were last computed) are tested
/// again; every other pair keeps what map.edges says of it (its edge, or none). With every polytope marked
/// this is update_connectivity; with the unmarked ones unchanged since the last update, the result is
/// the same as update_connectivity's. Throws std::invalid_argument when the sizes differ.
ConnectivityStats update_connectivity_of(TopoMap& map, double min_depth, const std::vector<bool>& changed);

}  // namespace topomap::mapping
