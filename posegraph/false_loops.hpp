#pragma once
/// \file
/// Corrupting a graph with false loop closures, for measuring how well a robust loss rejects them.

#include <cstdint>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

struct FalseLoopOptions {
  double fraction = 0.1;   ///< loops added, as a fraction of the graph's edge count before adding
  std::uint64_t seed = 1;  ///< the same seed gives the same loops
  /// Each translation component is uniform in [-range, range] (m); 0 means the median translation
  /// length of the graph's edges, so that false loops look like near-by matches.
  double translation_range = 0.0;
  RobustLoss loss = RobustLoss::cauchy(1.0);  ///< given to the added loop edges
};

/// Adds round(fraction x edge count) loop edges between random pairs of distinct nodes that no
/// existing edge joins. The measurement is random: translation as in FalseLoopOptions, rotation uniform
/// over SO(3) (uniform yaw for SE(2)). The information is copied from a randomly chosen existing edge,
/// so a false loop is as confident as a true one. Returns the number added.
/// Throws std::invalid_argument for a graph with fewer than 3 nodes or no edges, a bad fraction, or
/// fewer unjoined node pairs than loops to add.
std::size_t add_false_loops(PoseGraph& graph, const FalseLoopOptions& options);

}  // namespace topomap::posegraph
