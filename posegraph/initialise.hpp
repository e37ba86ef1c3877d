#pragma once
/// \file
/// Initial poses for a graph given by its edges alone (a g2o file without vertex lines).

#include <Eigen/Geometry>
#include <map>
#include <vector>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

/// Poses T_world_node for every node named by `edges`, obtained by composing measurements along a
/// spanning tree rooted at the smallest id (which gets the identity). The tree follows odometry edges
/// wherever they reach and uses a loop edge only to reach nodes that no chain of odometry edges does,
/// because loop edges are the ones that may be wrong. Edges are followed in either direction.
/// Throws std::invalid_argument naming a node that no edge path joins to the root.
std::map<NodeId, Eigen::Isometry3d> chain_edges(const std::vector<Edge>& edges);

}  // namespace topomap::posegraph
