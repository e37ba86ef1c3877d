#pragma once
/// \file
/// The pairwise-consistency loop gate (after the idea of Mangelson et al., "Pairwise Consistent
/// Measurement Set Maximization", ICRA 2018): loops are tested against the odometry chain and against
/// each other through it, before any solve and independently of the graph's poses, and the largest set
/// of mutually consistent loops is kept. docs/algorithm.md states the maths.

#include <cstddef>
#include <vector>

#include "posegraph/odometry_chain.hpp"
#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

struct ConsistencyOptions {
  /// A cycle is inconsistent when its chi2, with the covariances scaled by the fitted factors (below),
  /// exceeds this; 0 turns the gate off.
  double threshold = 0.0;
  /// Two loops are compared only when both their first ends and their second ends lie within this many
  /// odometry steps of each other (a longer chain makes the test weak and the pair count quadratic).
  std::size_t window = 50;
  /// Components of the inconsistency graph up to this many loops are solved exactly; larger ones greedily.
  std::size_t exact_limit = 40;
  /// A loop whose ends lie within `window` steps is also rejected when its translation disagrees with the
  /// chain between its ends by more than this fraction of the distance the chain travels (at least a tenth
  /// of the median odometry step): over a short stretch odometry does not err by half the way travelled,
  /// whatever the information matrices claim (they misstate the noise; the chi2 test above depends on them).
  /// On the benchmark graphs the true loops within 50 steps disagree by at most 0.195 of their chain (intel;
  /// sphere2500 0.155, city10000 0.044, parking-garage 0.003); a near-identity false loop two steps apart on
  /// sphere2500 by 1.14. 0 turns the rule off.
  double max_chain_disagreement = 0.5;
};

struct ConsistencyResult {
  std::vector<std::size_t> rejected;  ///< indices into graph.edges(), increasing
  std::size_t chain_rejected = 0;     ///< of them, loops inconsistent with the chain between their ends
  /// of those, the loops rejected only by max_chain_disagreement (their chi2 was under the threshold)
  std::size_t disagreement_rejected = 0;
  std::size_t loops_tested = 0;  ///< loop edges with distinct ends
  std::size_t pairs_tested = 0;
  std::size_t pairs_inconsistent = 0;  ///< among loops that passed the chain test
  std::size_t greedy_components = 0;   ///< components too large to solve exactly (0: the result is exact)
  /// The factors on the information's translation and rotation variances that make the median pair-cycle
  /// chi2 (rotation part first, then the whole) that of a chi-squared variable with as many degrees of
  /// freedom; each in [1e-12, 1e6].
  CovarianceScale scale;
};

/// Runs the gate. Loops whose ends lie in different stretches of the odometry chain (posegraph/
/// odometry_chain.hpp) cannot be tested and are kept. Throws std::invalid_argument for a negative or
/// non-finite threshold or max_chain_disagreement, or a zero window.
ConsistencyResult consistent_loops(const PoseGraph& graph, const ConsistencyOptions& options);

}  // namespace topomap::posegraph
