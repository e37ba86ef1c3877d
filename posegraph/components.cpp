#include "posegraph/components.hpp"

#include <algorithm>
#include <numeric>

namespace topomap::posegraph {

namespace {

/// Union-find with path halving; small enough to keep here.
std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

Components connected_components(const PoseGraph& graph, const std::vector<bool>& use_edge) {
  const std::size_t n = graph.nodes().size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    if (!use_edge.empty() && !use_edge[k]) continue;
    const Edge& edge = graph.edges()[k];
    const std::size_t a = find_root(parent, graph.index_of(edge.from));
    const std::size_t b = find_root(parent, graph.index_of(edge.to));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the component's first node
  }
  Components result;
  result.component.assign(n, 0);
  std::vector<std::size_t> number_of_root(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t root = find_root(parent, i);
    if (number_of_root[root] == n) {
      number_of_root[root] = result.sizes.size();
      result.sizes.push_back(0);
    }
    result.component[i] = number_of_root[root];
    ++result.sizes[result.component[i]];
  }
  return result;
}

std::vector<bool> gauge_nodes(const PoseGraph& graph, const std::vector<bool>& use_edge) {
  const Components components = connected_components(graph, use_edge);
  std::vector<bool> held(graph.nodes().size(), false);
  std::vector<bool> component_has_fixed(components.count(), false);
  for (std::size_t i = 0; i < held.size(); ++i) {
    if (graph.nodes()[i].fixed) {
      held[i] = true;
      component_has_fixed[components.component[i]] = true;
    }
  }
  std::vector<bool> component_done = component_has_fixed;
  for (std::size_t i = 0; i < held.size(); ++i) {
    const std::size_t c = components.component[i];
    if (!component_done[c]) {
      held[i] = true;
      component_done[c] = true;
    }
  }
  return held;
}

}  // namespace topomap::posegraph
