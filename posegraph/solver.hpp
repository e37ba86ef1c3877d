#pragma once
/// \file
/// Optimising a pose graph: Levenberg-Marquardt on Ceres with a sparse Cholesky solver, quaternions on
/// Ceres' EigenQuaternionManifold (SE(3)) or (x, y, yaw) parameters (SE(2)), the gauge held by the
/// graph's gauge nodes: the fixed ones, and the first node of each connected component that has none
/// (posegraph/components.hpp).

#include <string>
#include <vector>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

struct SolverOptions {
  /// Levenberg-Marquardt iterations per solve. The benchmark graphs converge in 2-17 from their own
  /// vertices or from chained odometry, torus3D in 68; robust solves with many false loops take
  /// hundreds, and other solvers are known to need ~150 (MIT-like 2D) to ~600 (Intel-like) on such
  /// graphs. A solve that reaches the cap is reported as not converged.
  int max_iterations = 1000;
  int num_threads = 1;               ///< threads for residual and Jacobian evaluation
  double max_seconds = 1.0e6;        ///< wall-clock limit of the solve, seconds
  double function_tolerance = 1e-6;  ///< stop when the relative cost decrease falls below this
  /// Levenberg-Marquardt's first trust-region radius (1 / damping). Large starts near Gauss-Newton,
  /// which suits the benchmark graphs (docs/benchmarks.md); a rejected step shrinks it.
  double initial_trust_region_radius = 1e12;
  /// When > 0: after the solve, loop edges whose chi2 (e^T Omega e) exceeds this are rejected and the
  /// graph is solved again without them, from the first solution, by plain least squares (the kept
  /// loops passed the gate); then the gate is tested again at that solution. 0 (and
  /// reject_loop_calibrated 0) keeps every edge and the robust solution.
  double reject_loop_chi2 = 0.0;
  /// When > 0: the gate also rejects loop edges whose chi2 exceeds this many times the graph's own
  /// residual level (posegraph/loop_gate.hpp: the median odometry chi2 over that of a chi-squared
  /// variable), i.e. a threshold in units of the noise the graph really has rather than the one its
  /// information matrices state. With either threshold set, the gate is repeated after each
  /// least-squares solve until it rejects the same loops twice (docs/algorithm.md).
  double reject_loop_calibrated = 0.0;
  /// When > 0: before any solve, the pairwise-consistency gate (posegraph/consistency_gate.hpp) rejects
  /// loops whose cycle with the odometry chain, or with other loops through it, has a chi2 above this
  /// (with the covariances rescaled to the graph's real noise), keeping the largest mutually consistent
  /// set; the rejected loops stay out of every later solve and gate round.
  double reject_inconsistent = 0.0;
  /// The consistency gate compares two loops when both pairs of ends lie within this many odometry steps.
  int consistency_window = 50;
  /// The consistency gate also rejects a loop within the window whose translation disagrees with the
  /// chain between its ends by more than this fraction of the distance travelled
  /// (ConsistencyOptions::max_chain_disagreement; 0: not this test).
  double max_chain_disagreement = 0.5;
  bool verbose = false;  ///< print Ceres' iterations and full report to stdout
};

struct SolveSummary {
  double chi2_initial = 0.0;       ///< g2o chi2 (posegraph/edge_error.hpp) before, no robust loss
  double chi2_final = 0.0;         ///< and after
  double objective_initial = 0.0;  ///< sum of rho(chi2) over edges before: what is minimised
  double objective_final = 0.0;    ///< and after
  int iterations = 0;              ///< Levenberg-Marquardt steps tried, both solves together
  double seconds = 0.0;            ///< wall-clock time of the solve(s), seconds
  /// Indices into graph.edges() of the loop edges rejected by the last round of the gate, increasing.
  /// Both gates' rejections together: the consistency gate's and the chi2 gate's last round.
  std::vector<std::size_t> rejected_edges;
  std::vector<std::size_t> inconsistent_edges;        ///< the consistency gate's rejections, increasing
  std::size_t consistency_pairs_tested = 0;           ///< loop pairs the consistency gate compared
  std::size_t consistency_disagreement_rejected = 0;  ///< of its rejections, by max_chain_disagreement alone
  double consistency_seconds = 0.0;                   ///< the consistency gate's wall-clock time, seconds
  std::size_t consistency_greedy_components = 0;      ///< components it covered greedily (0: exact)
  /// The consistency gate's fitted factors on the information's translation and rotation variances.
  double consistency_translation_scale = 0.0;
  double consistency_rotation_scale = 0.0;
  int gate_rounds = 0;           ///< least-squares solves after a gate (0: the gate rejected nothing)
  double residual_level = 0.0;   ///< posegraph/loop_gate.hpp's residual_level at the final poses
  double chi2_final_kept = 0.0;  ///< chi2 after, over the edges not rejected
  /// Ceres returned a usable solution (the poses were written back) and the chi2 is finite. False for
  /// a graph without nodes.
  bool usable = false;
  /// Every solve stopped on a convergence test (function, gradient or parameter tolerance), not on the
  /// iteration cap or the time limit. A graph with nodes but no edges is converged (nothing to do).
  bool converged = false;
  std::size_t components = 0;  ///< connected components of the graph (each gets its own gauge)
  std::string message;         ///< Ceres' termination reason
};

/// Optimises the poses of `graph` in place and reports. A graph without edges is left as it is.
/// The graph's edges are never changed: rejected loops are only reported.
/// Throws std::invalid_argument for invalid options.
SolveSummary solve(PoseGraph& graph, const SolverOptions& options = {});

/// The objective at the current poses as Ceres evaluates it (twice its cost, i.e. in chi2 units),
/// robust losses applied. Equals robust_objective(graph) when the residuals are right.
double evaluate_objective(const PoseGraph& graph);

}  // namespace topomap::posegraph
