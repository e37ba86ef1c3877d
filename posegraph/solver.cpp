#include "posegraph/solver.hpp"

#include <ceres/problem.h>
#include <ceres/solver.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "posegraph/ceres_problem.hpp"
#include "posegraph/edge_error.hpp"

namespace topomap::posegraph {

namespace {

ceres::Solver::Options ceres_options(const SolverOptions& options) {
  if (options.max_iterations < 0 || options.num_threads < 1 || !(options.max_seconds > 0.0) ||
      !(options.initial_trust_region_radius > 0.0)) {
    throw std::invalid_argument(
        "solver options: need iterations >= 0, threads >= 1, time limit > 0, radius > 0");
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
  summary.message = ceres_summary.message;
}

/// Marks as unused the loop edges whose chi2 exceeds the threshold; returns their indices.
std::vector<std::size_t> reject_loops(const PoseGraph& graph, double threshold, std::vector<bool>& use_edge) {
  std::vector<std::size_t> rejected;
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    const Edge& edge = graph.edges()[k];
    if (edge.kind == EdgeKind::kLoop && edge_chi2(graph, edge) > threshold) {
      use_edge[k] = false;
      rejected.push_back(k);
    }
  }
  return rejected;
}

}  // namespace

SolveSummary solve(PoseGraph& graph, const SolverOptions& options) {
  const ceres::Solver::Options solver_options = ceres_options(options);
  if (options.reject_loop_chi2 < 0.0) throw std::invalid_argument("solver options: reject_loop_chi2 < 0");
  SolveSummary summary;
  summary.chi2_initial = chi2(graph);
  summary.objective_initial = robust_objective(graph);
  summary.usable = true;
  summary.message = "no edges: nothing to optimise";
  std::vector<bool> use_edge(graph.edges().size(), true);
  if (!graph.edges().empty()) {
    solve_once(graph, use_edge, true, solver_options, summary);
    if (options.reject_loop_chi2 > 0.0 && summary.usable) {
      summary.rejected_edges = reject_loops(graph, options.reject_loop_chi2, use_edge);
      // The kept loops passed the chi2 gate: they are inliers, weighted fully by least squares.
      if (!summary.rejected_edges.empty()) solve_once(graph, use_edge, false, solver_options, summary);
    }
  }
  summary.chi2_final = chi2(graph);
  summary.objective_final = robust_objective(graph);
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    if (use_edge[k]) summary.chi2_final_kept += edge_chi2(graph, graph.edges()[k]);
  }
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
