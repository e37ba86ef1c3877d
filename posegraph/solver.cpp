#include "posegraph/solver.hpp"

#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "posegraph/edge_error.hpp"
#include "posegraph/residuals.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph {

namespace {

/// The parameters of one node: SE(3) uses position (3) and quaternion (4, x y z w);
/// SE(2) uses (x, y, yaw) in `position` and leaves the quaternion unused.
struct NodeState {
  double position[3];
  double quaternion[4];
};

/// A Ceres problem mirroring a pose graph; poses go in on construction and out with write_back().
class CeresProblem {
 public:
  explicit CeresProblem(const PoseGraph& graph) : graph_(graph), states_(graph.nodes().size()) {
    ceres::Problem::Options problem_options;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_ = std::make_unique<ceres::Problem>(problem_options);
    for (std::size_t i = 0; i < states_.size(); ++i) load(i);
    for (const Edge& edge : graph.edges()) add_residual(edge);
    for (std::size_t i = 0; i < states_.size(); ++i) {
      if (graph.is_held(i)) hold(i);
    }
  }

  ceres::Problem& problem() { return *problem_; }

  void write_back(PoseGraph& graph) const {
    for (std::size_t i = 0; i < states_.size(); ++i) {
      const NodeState& s = states_[i];
      Eigen::Isometry3d pose;
      if (graph.dimension() == Dimension::kSE2) {
        pose = planar_pose(s.position[0], s.position[1], s.position[2]);
      } else {
        pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond(s.quaternion).normalized().toRotationMatrix();
        pose.translation() = Eigen::Vector3d(s.position);
      }
      graph.set_pose(graph.nodes()[i].id, pose);
    }
  }

 private:
  void load(std::size_t i) {
    const Eigen::Isometry3d& pose = graph_.nodes()[i].T_world_node;
    NodeState& s = states_[i];
    Eigen::Map<Eigen::Vector3d>(s.position) = pose.translation();
    if (graph_.dimension() == Dimension::kSE2) s.position[2] = yaw_of(pose);
    Eigen::Map<Eigen::Quaterniond>(s.quaternion) = Eigen::Quaterniond(pose.linear()).normalized();
  }

  void add_residual(const Edge& edge) {
    NodeState& from = states_[graph_.index_of(edge.from)];
    NodeState& to = states_[graph_.index_of(edge.to)];
    ceres::LossFunction* loss = internal::make_loss(edge.loss);
    if (graph_.dimension() == Dimension::kSE2) {
      problem_->AddResidualBlock(internal::make_se2_cost(edge), loss, from.position, to.position);
      return;
    }
    problem_->AddResidualBlock(internal::make_se3_cost(edge), loss, from.position, from.quaternion,
                               to.position, to.quaternion);
    problem_->SetManifold(from.quaternion, &quaternion_manifold_);
    problem_->SetManifold(to.quaternion, &quaternion_manifold_);
  }

  void hold(std::size_t i) {
    NodeState& s = states_[i];
    if (problem_->HasParameterBlock(s.position)) problem_->SetParameterBlockConstant(s.position);
    if (problem_->HasParameterBlock(s.quaternion)) problem_->SetParameterBlockConstant(s.quaternion);
  }

  const PoseGraph& graph_;
  std::vector<NodeState> states_;  // never resized: Ceres holds pointers into it
  ceres::EigenQuaternionManifold quaternion_manifold_;
  std::unique_ptr<ceres::Problem> problem_;
};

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

}  // namespace

SolveSummary solve(PoseGraph& graph, const SolverOptions& options) {
  const ceres::Solver::Options solver_options = ceres_options(options);
  SolveSummary summary;
  summary.chi2_initial = chi2(graph);
  summary.objective_initial = robust_objective(graph);
  if (graph.edges().empty()) {
    summary.chi2_final = summary.chi2_initial;
    summary.objective_final = summary.objective_initial;
    summary.usable = true;
    summary.message = "no edges: nothing to optimise";
    return summary;
  }
  CeresProblem problem(graph);
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options, &problem.problem(), &ceres_summary);
  problem.write_back(graph);
  if (options.verbose) std::cout << ceres_summary.FullReport() << "\n";
  summary.chi2_final = chi2(graph);
  summary.objective_final = robust_objective(graph);
  // Ceres lists the evaluation at the start as iteration 0.
  summary.iterations = static_cast<int>(ceres_summary.iterations.size()) - 1;
  summary.seconds = ceres_summary.total_time_in_seconds;
  summary.usable = ceres_summary.IsSolutionUsable() && std::isfinite(summary.chi2_final);
  summary.message = ceres_summary.message;
  return summary;
}

double evaluate_objective(const PoseGraph& graph) {
  if (graph.edges().empty()) return 0.0;
  CeresProblem problem(graph);
  double cost = 0.0;
  problem.problem().Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  return 2.0 * cost;
}

}  // namespace topomap::posegraph
