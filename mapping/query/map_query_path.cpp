// Shortest free-space path: A* (Dijkstra guided by the straight-line distance to the goal, a consistent
// heuristic, so the first path found is the shortest) over the overlap points, moving between two overlaps
// through the polytope they share (a straight segment inside it, by convexity).
#include <algorithm>
#include <limits>
#include <queue>

#include "mapping/query/map_query.hpp"

namespace topomap::mapping {

FreePath MapIndex::search(const Eigen::Vector3d& from, const std::vector<PolytopeId>& start,
                          const Eigen::Vector3d& to, const std::vector<PolytopeId>& goal) const {
  const std::size_t edges = map_.edges.size(), source = edges, target = edges + 1;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> distance(edges + 2, kInfinity);
  std::vector<std::size_t> previous(edges + 2, kNone);
  std::vector<PolytopeId> via(edges + 2, 0);
  std::vector<char> is_goal(map_.polytopes.size(), 0), closed(edges + 2, 0);
  for (const PolytopeId k : goal) is_goal[k] = 1;

  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  auto point_of = [&](std::size_t node) -> const Eigen::Vector3d& {
    return node == source ? from : node == target ? to : map_.edges[node].point_world;
  };
  auto relax = [&](std::size_t node, std::size_t next, PolytopeId through) {
    const double d = distance[node] + (point_of(next) - point_of(node)).norm();
    if (d < distance[next]) {
      distance[next] = d;
      previous[next] = node;
      via[next] = through;
      queue.push({d + (to - point_of(next)).norm(), next});
    }
  };
  // Leaving `node` through polytope k: to every overlap of k, and to the goal when k holds it.
  auto expand = [&](std::size_t node, PolytopeId k) {
    if (is_goal[k]) relax(node, target, k);
    for (std::size_t n = incident_begin_[k]; n < incident_begin_[k + 1]; ++n) {
      if (incident_[n] != node) relax(node, incident_[n], k);
    }
  };

  distance[source] = 0.0;
  for (const PolytopeId k : start) expand(source, k);
  while (!queue.empty()) {
    const std::size_t node = queue.top().second;
    queue.pop();
    if (closed[node]) continue;
    closed[node] = 1;
    if (node == target) break;
    expand(node, map_.edges[node].i);
    expand(node, map_.edges[node].j);
  }

  FreePath path;
  if (distance[target] == kInfinity) {
    path.reason = "no chain of overlapping polytopes joins the start to the goal";
    return path;
  }
  path.found = true;
  path.length_m = distance[target];
  for (std::size_t node = target; node != source; node = previous[node]) {
    path.waypoints.push_back(point_of(node));
    path.polytopes.push_back(via[node]);
  }
  path.waypoints.push_back(from);
  std::reverse(path.waypoints.begin(), path.waypoints.end());
  std::reverse(path.polytopes.begin(), path.polytopes.end());
  return path;
}

}  // namespace topomap::mapping
