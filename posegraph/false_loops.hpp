#pragma once
/// \file
/// Corrupting a graph with false loop closures, for measuring how well a robust loss rejects them.

#include <cstdint>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

/// What a false loop's measurement looks like.
enum class FalseLoopKind {
  /// A random relative pose: translation as in FalseLoopOptions, rotation uniform over SO(3) (uniform
  /// yaw for SE(2)). Mostly far from what the graph says, so a chi2 gate sees it easily.
  kRandom,
  /// Perceptual aliasing: two places that look alike, registered as "the same place". The measurement is
  /// near the identity: each translation component uniform in [-0.05, 0.05] x the median edge length, a
  /// rotation of at most 0.05 rad about a random axis (about z for SE(2)). Between two nodes that happen
  /// to be close it is a small, plausible error.
  kNearIdentity,
};

struct FalseLoopOptions {
  FalseLoopKind kind = FalseLoopKind::kRandom;
  double fraction = 0.1;   ///< loops added, as a fraction of the graph's edge count before adding
  std::uint64_t seed = 1;  ///< the same seed gives the same loops
  /// kRandom: each translation component is uniform in [-range, range] (m); 0 means the median
  /// translation length of the graph's edges, so that false loops look like near-by matches.
  double translation_range = 0.0;
  RobustLoss loss = RobustLoss::cauchy(1.0);  ///< given to the added loop edges
};

/// Adds round(fraction x edge count) loop edges between random pairs of distinct nodes that no
/// existing edge joins. The measurement is drawn as FalseLoopKind says. The information is copied from a
/// randomly chosen existing edge, so a false loop is as confident as a true one. Returns the number added.
/// Throws std::invalid_argument for a graph with fewer than 3 nodes or no edges, a bad fraction, or
/// fewer unjoined node pairs than loops to add.
std::size_t add_false_loops(PoseGraph& graph, const FalseLoopOptions& options);

}  // namespace topomap::posegraph
