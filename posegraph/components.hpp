#pragma once
/// \file
/// The connected components of a pose graph and the gauge they need. A graph's cost is invariant to one
/// rigid motion per connected component, so each component must have a held node: without one its
/// normal equations are singular and its placement is arbitrary.

#include <cstddef>
#include <vector>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

struct Components {
  /// component[i] is the component of graph.nodes()[i]; components are numbered 0, 1, ... in the order
  /// of their first node in graph.nodes().
  std::vector<std::size_t> component;
  std::vector<std::size_t> sizes;  ///< nodes per component
  std::size_t count() const { return sizes.size(); }
};

/// Components over the graph's edges that `use_edge` selects (empty: all; a node without edges is a
/// component of its own).
Components connected_components(const PoseGraph& graph, const std::vector<bool>& use_edge = {});

/// The nodes the solver holds: every node marked fixed, and in each component that has no fixed node
/// its first node (in graph.nodes() order); components over the edges `use_edge` selects. For a
/// connected graph this is PoseGraph::is_held.
std::vector<bool> gauge_nodes(const PoseGraph& graph, const std::vector<bool>& use_edge = {});

}  // namespace topomap::posegraph
