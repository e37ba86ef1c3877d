#include "posegraph/solver.hpp"

#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "posegraph/ceres_problem.hpp"
#include "posegraph/components.hpp"
#include "posegraph/consistency_gate.hpp"
#include "posegraph/edge_error.hpp"
#include "posegraph/loop_gate.hpp"

namespace topomap::posegraph {

namespace {

ceres::Solver::Options ceres_options(const SolverOptions& options) {
  if (options.max_iterations < 0 || options.num_threads < 1 || !(options.max_seconds > 0.0) ||
      !(options.initial_trust_region_radius > 0.0) || !(options.initial_trust_region_radius <= 1e16) ||
      !(options.function_tolerance >= 0.0 && options.function_tolerance < 1.0)) {
    throw std::invalid_argument(
        "solver options: need iterations >= 0, threads >= 1, time limit > 0, radius in (0, 1e16], "
        "function tolerance in [0, 1)");
  }
  ceres::Solver::Options ceres;
  ceres.minimizer_type = ceres::TRUST_REGION;
  ceres.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  ceres.initial_trust_region_radius = options.initial_trust_region_radius;
  ceres.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  ceres.sparse_linear_algebra_library_type =
      ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ? ceres::SUITE_SPARSE
                                                                            : ceres::EIGEN_SPARSE;
  ceres.max_num_iterations = options.max_iterations;
  ceres.num_threads = options.num_threads;
  ceres.max_solver_time_in_seconds = options.max_seconds;
  ceres.function_tolerance = options.function_tolerance;
  ceres.minimizer_progress_to_stdout = options.verbose;
  ceres.logging_type = options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  // Ceres checks its options again inside Solve() and only logs what it refuses; ask it first, so that a
  // bad option is an exception in the caller's terms rather than a line of Ceres' log.
  std::string problem;
  if (!ceres.IsValid(&problem)) throw std::invalid_argument("solver options: " + problem);
  return ceres;
}

/// Solves over the edges `use_edge` selects, writes the poses back and adds to the summary's counts.
void solve_once(PoseGraph& graph, const std::vector<bool>& use_edge, bool with_losses,
                const ceres::Solver::Options& options, SolveSummary& summary) {
  internal::CeresProblem problem(graph, use_edge, with_losses);
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(options, &problem.problem(), &ceres_summary);
  problem.write_back(graph);
  if (options.minimizer_progress_to_stdout) std::cout << ceres_summary.FullReport() << "\n";
  // Ceres lists the evaluation at the start as iteration 0.
  summary.iterations += static_cast<int>(ceres_summary.iterations.size()) - 1;
  summary.seconds += ceres_summary.total_time_in_seconds;
  summary.usable = ceres_summary.IsSolutionUsable();
  summary.converged = summary.converged && ceres_summary.termination_type == ceres::CONVERGENCE;
  summary.message = ceres_summary.message;
}

/// Rounds of gate and least-squares solve at most (the gate is then at a fixed point in practice: the
/// benchmark graphs need 2 or 3).
constexpr int kMaxGateRounds = 6;

/// The gate, iterated to a fixed point (max-mixture style, with hard choices): every loop is tested at
/// the current solution, those rejected are left out, the rest solved by least squares from there, and
/// the test repeated at that solution -- rejected loops included, so a true loop rejected at a solution
/// bent by false ones comes back, and a false loop that passed at the bent solution is caught once the
/// others are gone. Stops when a round rejects the same loops as the one before.
/// Loops in `excluded` (the consistency gate's) are neither tested nor used.
void gate_and_solve(PoseGraph& graph, const LoopGate& gate, const ceres::Solver::Options& solver_options,
                    const std::vector<bool>& excluded, std::vector<bool>& use_edge, SolveSummary& summary) {
  std::vector<std::size_t> previous;
  for (int round = 0; round < kMaxGateRounds && summary.usable; ++round) {
    std::vector<std::size_t> rejected = gate_loops(graph, gate, use_edge);
    rejected.erase(
        std::remove_if(rejected.begin(), rejected.end(), [&](std::size_t k) { return excluded[k]; }),
        rejected.end());
    if (rejected == previous) break;  // the first round: nothing rejected, the robust solution stays
    for (std::size_t k = 0; k < use_edge.size(); ++k) use_edge[k] = !excluded[k];
    for (const std::size_t k : rejected) use_edge[k] = false;
    ++summary.gate_rounds;
    // The kept loops passed the chi2 gate: they are inliers, weighted fully by least squares.
    solve_once(graph, use_edge, false, solver_options, summary);
    previous = rejected;
  }
  summary.rejected_edges = previous;
}

}  // namespace

SolveSummary solve(PoseGraph& graph, const SolverOptions& options) {
  const ceres::Solver::Options solver_options = ceres_options(options);
  const LoopGate gate{options.reject_loop_chi2, options.reject_loop_calibrated};
  if (!(gate.chi2 >= 0.0 && std::isfinite(gate.chi2) && gate.calibrated >= 0.0 &&
        std::isfinite(gate.calibrated) && options.reject_inconsistent >= 0.0 &&
        std::isfinite(options.reject_inconsistent))) {
    throw std::invalid_argument(
        "solver options: reject_loop_chi2, reject_loop_calibrated and reject_inconsistent must be finite "
        "and >= 0");
  }
  if (options.consistency_window < 1) throw std::invalid_argument("solver options: consistency_window < 1");
  if (!(options.max_chain_disagreement >= 0.0 && std::isfinite(options.max_chain_disagreement)))
    throw std::invalid_argument("solver options: max_chain_disagreement must be finite and >= 0");
  SolveSummary summary;
  summary.chi2_initial = chi2(graph);
  summary.objective_initial = robust_objective(graph);
  summary.components = connected_components(graph).count();
  summary.usable = !graph.nodes().empty();
  summary.converged = summary.usable;
  summary.message = graph.nodes().empty() ? "empty graph: no nodes" : "no edges: nothing to optimise";
  std::vector<bool> use_edge(graph.edges().size(), true);
  std::vector<bool> excluded(graph.edges().size(), false);
  if (options.reject_inconsistent > 0.0) {
    ConsistencyOptions consistency;
    consistency.threshold = options.reject_inconsistent;
    consistency.window = static_cast<std::size_t>(options.consistency_window);
    consistency.max_chain_disagreement = options.max_chain_disagreement;
    const auto start = std::chrono::steady_clock::now();
    const ConsistencyResult result = consistent_loops(graph, consistency);
    summary.consistency_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.inconsistent_edges = result.rejected;
    summary.consistency_pairs_tested = result.pairs_tested;
    summary.consistency_disagreement_rejected = result.disagreement_rejected;
    summary.consistency_greedy_components = result.greedy_components;
    summary.consistency_translation_scale = result.scale.translation;
    summary.consistency_rotation_scale = result.scale.rotation;
    for (const std::size_t k : result.rejected) excluded[k] = true, use_edge[k] = false;
  }
  if (!graph.edges().empty()) {
    solve_once(graph, use_edge, true, solver_options, summary);
    if (gate.active()) gate_and_solve(graph, gate, solver_options, excluded, use_edge, summary);
  }
  summary.rejected_edges.insert(summary.rejected_edges.end(), summary.inconsistent_edges.begin(),
                                summary.inconsistent_edges.end());
  std::sort(summary.rejected_edges.begin(), summary.rejected_edges.end());
  summary.chi2_final = chi2(graph);
  summary.objective_final = robust_objective(graph);
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    if (use_edge[k]) summary.chi2_final_kept += edge_chi2(graph, graph.edges()[k]);
  }
  summary.residual_level = residual_level(graph, use_edge);
  summary.usable = summary.usable && std::isfinite(summary.chi2_final);
  return summary;
}

double evaluate_objective(const PoseGraph& graph) {
  if (graph.edges().empty()) return 0.0;
  internal::CeresProblem problem(graph);
  double cost = 0.0;
  problem.problem().Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  return 2.0 * cost;
}

}  // namespace topomap::posegraph
