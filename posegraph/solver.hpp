#pragma once
/// \file
/// Optimising a pose graph: Levenberg-Marquardt on Ceres with a sparse Cholesky solver, quaternions on
/// Ceres' EigenQuaternionManifold (SE(3)) or (x, y, yaw) parameters (SE(2)), the gauge held by the
/// graph's held nodes (PoseGraph::is_held).

#include <string>
#include <vector>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

struct SolverOptions {
  int max_iterations = 100;          ///< Levenberg-Marquardt iterations
  int num_threads = 1;               ///< threads for residual and Jacobian evaluation
  double max_seconds = 1.0e6;        ///< wall-clock limit of the solve, seconds
  double function_tolerance = 1e-6;  ///< stop when the relative cost decrease falls below this
  /// Levenberg-Marquardt's first trust-region radius (1 / damping). Large starts near Gauss-Newton,
  /// which suits the benchmark graphs (docs/benchmarks.md); a rejected step shrinks it.
  double initial_trust_region_radius = 1e12;
  /// When > 0: after the solve, loop edges whose chi2 (e^T Omega e) exceeds this are rejected and the
  /// graph is solved again without them, from the first solution, by plain least squares (the kept
  /// loops passed the gate). 0 keeps every edge and the robust solution.
  double reject_loop_chi2 = 0.0;
  bool verbose = false;  ///< print Ceres' iterations and full report to stdout
};

struct SolveSummary {
  double chi2_initial = 0.0;       ///< g2o chi2 (posegraph/edge_error.hpp) before, no robust loss
  double chi2_final = 0.0;         ///< and after
  double objective_initial = 0.0;  ///< sum of rho(chi2) over edges before: what is minimised
  double objective_final = 0.0;    ///< and after
  int iterations = 0;              ///< Levenberg-Marquardt steps tried, both solves together
  double seconds = 0.0;            ///< wall-clock time of the solve(s), seconds
  /// Indices into graph.edges() of the loop edges rejected (SolverOptions::reject_loop_chi2).
  std::vector<std::size_t> rejected_edges;
  double chi2_final_kept = 0.0;  ///< chi2 after, over the edges not rejected
  bool usable = false;           ///< Ceres returned a usable solution and the cost is finite
  std::string message;           ///< Ceres' termination reason
};

/// Optimises the poses of `graph` in place and reports. A graph without edges is left as it is.
/// The graph's edges are never changed: rejected loops are only reported.
/// Throws std::invalid_argument for invalid options.
SolveSummary solve(PoseGraph& graph, const SolverOptions& options = {});

/// The objective at the current poses as Ceres evaluates it (twice its cost, i.e. in chi2 units),
/// robust losses applied. Equals robust_objective(graph) when the residuals are right.
double evaluate_objective(const PoseGraph& graph);

}  // namespace topomap::posegraph
