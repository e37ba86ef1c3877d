#include "posegraph/initialise.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace topomap::posegraph {

namespace {

/// An edge seen from one of its ends: the other end and the transform T_here_there.
struct Neighbour {
  NodeId there;
  Eigen::Isometry3d T_here_there;
  bool is_loop;
};

std::unordered_map<NodeId, std::vector<Neighbour>> adjacency(const std::vector<Edge>& edges) {
  std::unordered_map<NodeId, std::vector<Neighbour>> neighbours;
  for (const Edge& edge : edges) {
    const bool is_loop = edge.kind == EdgeKind::kLoop;
    neighbours[edge.from].push_back({edge.to, edge.T_from_to, is_loop});
    neighbours[edge.to].push_back({edge.from, edge.T_from_to.inverse(), is_loop});
  }
  return neighbours;
}

}  // namespace

std::map<NodeId, Eigen::Isometry3d> chain_edges(const std::vector<Edge>& edges) {
  std::map<NodeId, Eigen::Isometry3d> T_world_node;
  if (edges.empty()) return T_world_node;
  const auto neighbours = adjacency(edges);
  NodeId root = edges.front().from;
  for (const auto& entry : neighbours) root = std::min(root, entry.first);

  // Dijkstra on (loop edges used, odometry edges used): odometry paths win over any path with a loop.
  using Cost = std::pair<std::size_t, std::size_t>;
  using Item = std::pair<Cost, NodeId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> frontier;
  std::unordered_map<NodeId, Cost> best;
  best[root] = {0, 0};
  T_world_node[root] = Eigen::Isometry3d::Identity();
  frontier.push({{0, 0}, root});
  std::unordered_map<NodeId, bool> done;
  while (!frontier.empty()) {
    const auto [cost, here] = frontier.top();
    frontier.pop();
    if (done[here]) continue;
    done[here] = true;
    for (const Neighbour& n : neighbours.at(here)) {
      const Cost through = {cost.first + (n.is_loop ? 1 : 0), cost.second + (n.is_loop ? 0 : 1)};
      const auto known = best.find(n.there);
      if (known != best.end() && known->second <= through) continue;
      best[n.there] = through;
      T_world_node[n.there] = T_world_node.at(here) * n.T_here_there;
      frontier.push({through, n.there});
    }
  }
  for (const auto& entry : neighbours) {
    if (T_world_node.count(entry.first) == 0) {
      throw std::invalid_argument("node " + std::to_string(entry.first) +
                                  " is not joined by any chain of edges to node " + std::to_string(root));
    }
  }
  return T_world_node;
}

}  // namespace topomap::posegraph
