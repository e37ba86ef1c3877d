#include "mapping/geometry/connectivity.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace topomap::mapping {

polytope::DeepestPoint overlap(const MapPolytope& p, const MapPolytope& q, polytope::DeepestPointLp& lp) {
  return lp.solve(p.A_world, p.b_world, q.A_world, q.b_world);
}

bool boxes_may_overlap(const MapPolytope& p, const MapPolytope& q, double min_depth) {
  const Eigen::Vector3d low = p.aabb_min.cwiseMax(q.aabb_min);
  const Eigen::Vector3d high = p.aabb_max.cwiseMin(q.aabb_max);
  return ((high - low).array() >= 2.0 * min_depth).all();
}

ConnectivityStats update_connectivity(TopoMap& map, double min_depth) {
  return update_connectivity_of(map, min_depth, std::vector<bool>(map.polytopes.size(), true));
}

ConnectivityStats update_connectivity_of(TopoMap& map, double min_depth, const std::vector<bool>& changed) {
  if (!(min_depth >= 0.0)) throw std::invalid_argument("update_connectivity: min_depth must be >= 0");
  const std::vector<MapPolytope>& polytopes = map.polytopes;
  if (changed.size() != polytopes.size())
    throw std::invalid_argument("update_connectivity_of: " + std::to_string(changed.size()) + " flags for " +
                                std::to_string(polytopes.size()) + " polytopes");
  // The edges between unchanged polytopes stay as they are; every other pair is found by the sweep.
  std::vector<OverlapEdge> edges;
  for (const OverlapEdge& edge : map.edges)
    if (edge.i < changed.size() && edge.j < changed.size() && !changed[edge.i] && !changed[edge.j])
      edges.push_back(edge);
  std::vector<std::size_t> by_min_x(polytopes.size());
  std::iota(by_min_x.begin(), by_min_x.end(), std::size_t{0});
  std::sort(by_min_x.begin(), by_min_x.end(), [&](std::size_t a, std::size_t b) {
    return polytopes[a].aabb_min.x() != polytopes[b].aabb_min.x()
               ? polytopes[a].aabb_min.x() < polytopes[b].aabb_min.x()
               : a < b;
  });

  ConnectivityStats stats;
  polytope::DeepestPointLp lp;
  std::vector<std::size_t> active;  // boxes whose x range may still reach the sweep position
  for (const std::size_t next : by_min_x) {
    const MapPolytope& q = polytopes[next];
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](std::size_t a) {
                                  return polytopes[a].aabb_max.x() - q.aabb_min.x() < 2.0 * min_depth;
                                }),
                 active.end());
    for (const std::size_t a : active) {
      const MapPolytope& p = polytopes[a];
      if ((!changed[a] && !changed[next]) || !boxes_may_overlap(p, q, min_depth)) continue;
      ++stats.box_pairs;
      const polytope::DeepestPoint deepest = overlap(p, q, lp);
      if (!deepest.solved) {
        ++stats.lp_failures;
        continue;
      }
      if (deepest.depth <= min_depth) continue;
      OverlapEdge edge;
      edge.i = std::min(p.id, q.id);
      edge.j = std::max(p.id, q.id);
      edge.depth = deepest.depth;
      edge.point_world = deepest.point;
      edges.push_back(edge);
    }
    active.push_back(next);
  }
  std::sort(edges.begin(), edges.end(),
            [](const OverlapEdge& a, const OverlapEdge& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  stats.edges = edges.size();
  map.edges = std::move(edges);
  return stats;
}

}  // namespace topomap::mapping
