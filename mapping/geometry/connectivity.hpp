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

}  // namespace topomap::mapping
