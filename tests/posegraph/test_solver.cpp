#include "posegraph/solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "posegraph/edge_error.hpp"
#include "posegraph/information.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph {
namespace {

Eigen::Isometry3d pose(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Matrix6d correlated_information() {
  Matrix6d a = Matrix6d::Identity() * 2.0;
  a.triangularView<Eigen::StrictlyUpper>().setConstant(0.4);
  a(0, 5) = -0.9;
  a(1, 4) = 0.7;
  return a.transpose() * a;
}

/// A helix of `count` nodes; ground truth poses, measurements exact.
std::vector<Eigen::Isometry3d> helix(int count) {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < count; ++i) {
    const double a = 0.3 * i;
    poses.push_back(
        pose(5 * std::cos(a), 5 * std::sin(a), 0.2 * i, 0.05 * std::sin(a), 0.02 * i, a + M_PI / 2));
  }
  return poses;
}

TEST(Solver, CeresCostIsChi2WithTheUpperFactorForNonDiagonalInformation) {
  PoseGraph graph;
  const Eigen::Isometry3d T_world_a = pose(0.5, -0.2, 0.1, 0.1, -0.05, 0.3);
  const Eigen::Isometry3d T_world_b = pose(1.9, 0.7, -0.3, -0.2, 0.15, 1.1);
  const Eigen::Isometry3d T_a_b_measured = pose(1.2, 0.4, 0.1, 0.05, 0.1, 0.5);
  const Matrix6d omega = correlated_information();
  graph.add_node(0, T_world_a);
  graph.add_node(1, T_world_b);
  graph.add_odometry_edge(0, 1, T_a_b_measured, omega);

  // By hand: delta = Z^-1 (X_a^-1 X_b), e = [t(delta); vec(q(delta)) with w >= 0], chi2 = e^T Omega e.
  const Eigen::Isometry3d delta = T_a_b_measured.inverse() * T_world_a.inverse() * T_world_b;
  Eigen::Quaterniond q(delta.linear());
  if (q.w() < 0) q.coeffs() *= -1.0;
  Eigen::Matrix<double, 6, 1> e;
  e << delta.translation(), q.vec();
  const double by_hand = e.dot(omega * e);
  EXPECT_NEAR(evaluate_objective(graph), by_hand, 1e-10 * by_hand);

  // The lower factor, as in Ceres' pose_graph_3d example, would give a different cost here.
  const Matrix6d lower = Eigen::LLT<Matrix6d>(omega).matrixL();
  const double with_lower = (lower * e).squaredNorm();
  EXPECT_GT(std::abs(with_lower - by_hand), 0.1 * by_hand);
}

TEST(Solver, Se2CeresCostIsChi2ForNonDiagonalInformation) {
  PoseGraph graph(Dimension::kSE2);
  graph.add_node(0, planar_pose(0.3, -0.4, 2.9));
  graph.add_node(1, planar_pose(1.5, 0.8, -2.8));
  Eigen::Matrix3d omega;
  omega << 3.0, 1.2, -0.8, 1.2, 2.0, 0.5, -0.8, 0.5, 5.0;
  graph.add_odometry_edge(0, 1, planar_pose(0.9, 0.2, 0.4), embed_se2_information(omega));
  EXPECT_NEAR(evaluate_objective(graph), chi2(graph), 1e-10 * chi2(graph));
}

TEST(Solver, RobustLossesAreAppliedAsInTheirFormula) {
  PoseGraph graph;
  graph.add_node(0, Eigen::Isometry3d::Identity());
  graph.add_node(1, pose(2, 1, 0, 0, 0, 0.5));
  graph.add_loop_edge(0, 1, Eigen::Isometry3d::Identity(), correlated_information(), RobustLoss::cauchy(0.7));
  graph.add_loop_edge(1, 0, pose(0.1, 0, 0, 0, 0, 0), correlated_information(), RobustLoss::huber(0.5));
  EXPECT_NEAR(evaluate_objective(graph), robust_objective(graph), 1e-10 * robust_objective(graph));
  EXPECT_LT(robust_objective(graph), chi2(graph));
}

PoseGraph noisy_helix_graph(int count, std::mt19937& random, double confidence = 1.0) {
  const auto truth = helix(count);
  std::normal_distribution<double> noise(0.0, 0.05);
  PoseGraph graph;
  for (int i = 0; i < count; ++i) {
    const Eigen::Isometry3d perturbation = i == 0 ? Eigen::Isometry3d::Identity()
                                                  : pose(noise(random), noise(random), noise(random),
                                                         noise(random), noise(random), noise(random));
    graph.add_node(i, truth[i] * perturbation);
  }
  for (int i = 0; i + 1 < count; ++i) {
    graph.add_odometry_edge(i, i + 1, truth[i].inverse() * truth[i + 1],
                            confidence * correlated_information());
  }
  for (int i = 0; i + 10 < count; i += 3) {
    graph.add_loop_edge(i, i + 10, truth[i].inverse() * truth[i + 10], confidence * correlated_information(),
                        RobustLoss::none());
  }
  return graph;
}

TEST(Solver, RecoversExactMeasurementsAndHoldsTheFirstNode) {
  std::mt19937 random(3);
  PoseGraph graph = noisy_helix_graph(40, random);
  const auto truth = helix(40);
  const SolveSummary summary = solve(graph);
  EXPECT_TRUE(summary.usable) << summary.message;
  EXPECT_GT(summary.chi2_initial, 1.0);
  EXPECT_LT(summary.chi2_final, 1e-12);
  EXPECT_GT(summary.iterations, 0);
  EXPECT_GE(summary.seconds, 0.0);
  EXPECT_TRUE(graph.pose(0).isApprox(truth[0], 1e-15));
  for (int i = 0; i < 40; ++i) EXPECT_TRUE(graph.pose(i).isApprox(truth[i], 1e-6)) << "node " << i;
}

TEST(Solver, FixedNodesReplaceTheDefaultGauge) {
  std::mt19937 random(4);
  PoseGraph graph = noisy_helix_graph(30, random);
  const Eigen::Isometry3d held = graph.pose(12);
  graph.set_fixed(12, true);
  solve(graph);
  EXPECT_TRUE(graph.pose(12).isApprox(held, 1e-15));
  EXPECT_FALSE(graph.pose(0).isApprox(helix(30)[0], 1e-6));  // node 0 moved with the rest
}

TEST(Solver, ZeroIterationsLeaveThePosesAndBadOptionsThrow) {
  std::mt19937 random(5);
  PoseGraph graph = noisy_helix_graph(20, random);
  const Eigen::Isometry3d before = graph.pose(7);
  SolverOptions options;
  options.max_iterations = 0;
  const SolveSummary summary = solve(graph, options);
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_NEAR(summary.chi2_final, summary.chi2_initial, 1e-9 * summary.chi2_initial);
  EXPECT_TRUE(graph.pose(7).isApprox(before, 1e-12));
  options.num_threads = 0;
  EXPECT_THROW(solve(graph, options), std::invalid_argument);
}

TEST(Solver, TimeLimitStopsEarlyAndThreadsGiveTheSameSolution) {
  std::mt19937 random(8);
  PoseGraph limited = noisy_helix_graph(40, random);
  PoseGraph one_thread = limited, two_threads = limited;
  SolverOptions options;
  options.max_seconds = 1e-9;
  const SolveSummary stopped = solve(limited, options);
  EXPECT_LE(stopped.iterations, 1);
  EXPECT_NE(stopped.message.find("time"), std::string::npos) << stopped.message;
  options = SolverOptions();
  const SolveSummary single = solve(one_thread, options);
  options.num_threads = 2;
  const SolveSummary dual = solve(two_threads, options);
  EXPECT_NEAR(single.chi2_final, dual.chi2_final, 1e-12);
  EXPECT_LT(single.chi2_final, stopped.chi2_final);
}

TEST(Solver, CauchyLossRejectsAGrossFalseLoop) {
  std::mt19937 random(6);
  const auto truth = helix(40);
  // Information 100 x that of the other tests: sigma ~ 5 cm, so that a 5 m wrong loop is a gross outlier.
  PoseGraph plain = noisy_helix_graph(40, random, 100.0);
  PoseGraph robust = plain;
  const Eigen::Isometry3d wrong = pose(3, -2, 1, 0.5, 0.3, 2.0);
  plain.add_loop_edge(5, 30, wrong, 100.0 * correlated_information(), RobustLoss::none());
  robust.add_loop_edge(5, 30, wrong, 100.0 * correlated_information(), RobustLoss::cauchy(1.0));
  solve(plain);
  solve(robust);
  double plain_worst = 0.0, robust_worst = 0.0;
  for (int i = 0; i < 40; ++i) {
    plain_worst = std::max(plain_worst, (plain.pose(i).translation() - truth[i].translation()).norm());
    robust_worst = std::max(robust_worst, (robust.pose(i).translation() - truth[i].translation()).norm());
  }
  EXPECT_GT(plain_worst, 0.1);
  // Cauchy's influence decays as 1/error but is not zero: a residual pull of a few cm remains.
  EXPECT_LT(robust_worst, 0.1);
  EXPECT_LT(robust_worst, 0.02 * plain_worst)
      << "robust " << robust_worst << " m, least squares " << plain_worst;
}

TEST(Solver, RejectingLoopsAboveAChi2DropsTheFalseLoopAndSolvesAgain) {
  std::mt19937 random(6);
  const auto truth = helix(40);
  PoseGraph graph = noisy_helix_graph(40, random, 100.0);
  graph.add_loop_edge(5, 30, pose(3, -2, 1, 0.5, 0.3, 2.0), 100.0 * correlated_information(),
                      RobustLoss::cauchy(1.0));
  SolverOptions options;
  options.reject_loop_chi2 = 100.0;
  const SolveSummary summary = solve(graph, options);
  ASSERT_EQ(summary.rejected_edges.size(), 1u);
  EXPECT_EQ(summary.rejected_edges[0], graph.edges().size() - 1);
  EXPECT_LT(summary.chi2_final_kept, 1e-12);
  EXPECT_GT(summary.chi2_final, 100.0);  // the rejected edge still counts in the graph's chi2
  for (int i = 0; i < 40; ++i) EXPECT_TRUE(graph.pose(i).isApprox(truth[i], 1e-6)) << "node " << i;
}

TEST(Solver, Se2GraphConvergesToTruth) {
  PoseGraph graph(Dimension::kSE2);
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<Eigen::Isometry3d> truth;
  for (int i = 0; i < 50; ++i)
    truth.push_back(planar_pose(10 * std::cos(0.2 * i), 10 * std::sin(0.2 * i), 0.2 * i + 1.6));
  for (int i = 0; i < 50; ++i) {
    graph.add_node(i,
                   i == 0 ? truth[0] : truth[i] * planar_pose(noise(random), noise(random), noise(random)));
  }
  for (int i = 0; i + 1 < 50; ++i)
    graph.add_odometry_edge(i, i + 1, truth[i].inverse() * truth[i + 1], Matrix6d::Identity());
  graph.add_loop_edge(0, 31, truth[0].inverse() * truth[31], Matrix6d::Identity(), RobustLoss::huber(1.0));
  const SolveSummary summary = solve(graph);
  EXPECT_LT(summary.chi2_final, 1e-12);
  for (int i = 0; i < 50; ++i) EXPECT_TRUE(graph.pose(i).isApprox(truth[i], 1e-6)) << "node " << i;
}

TEST(Solver, SolvesAgainAfterNodesAndLoopsAreAdded) {
  // How the mapping module uses it: grow the graph, solve after each loop closure.
  const auto truth = helix(30);
  PoseGraph graph;
  graph.add_node(0, truth[0]);
  for (int i = 1; i < 30; ++i) {
    const Eigen::Isometry3d drift = pose(0.01, 0, 0, 0, 0, 0.005);
    const Eigen::Isometry3d T_prev_this = truth[i - 1].inverse() * truth[i];
    graph.add_node(i, graph.pose(i - 1) * T_prev_this * drift);
    graph.add_odometry_edge(i - 1, i, T_prev_this * drift, Matrix6d::Identity());
    if (i % 10 == 9) {
      graph.add_loop_edge(0, i, truth[0].inverse() * truth[i], Matrix6d::Identity() * 100,
                          RobustLoss::cauchy(1));
      const SolveSummary summary = solve(graph);
      EXPECT_LE(summary.objective_final, summary.objective_initial);
      EXPECT_LT((graph.pose(i).translation() - truth[i].translation()).norm(), 0.05);
    }
  }
}

}  // namespace
}  // namespace topomap::posegraph

namespace topomap::posegraph {
namespace {

// Issue 12: stopping on the iteration cap is not convergence; a converged solve says so.
TEST(Solver, IterationCapIsReportedAsNotConverged) {
  std::mt19937 random(9);
  PoseGraph capped = noisy_helix_graph(40, random);
  PoseGraph free_run = capped;
  SolverOptions options;
  options.max_iterations = 1;
  const SolveSummary stopped = solve(capped, options);
  EXPECT_TRUE(stopped.usable);
  EXPECT_FALSE(stopped.converged) << stopped.message;
  EXPECT_NE(stopped.message.find("iterations"), std::string::npos) << stopped.message;
  const SolveSummary done = solve(free_run);
  EXPECT_TRUE(done.converged) << done.message;
  EXPECT_EQ(SolverOptions().max_iterations, 1000);
}

// Options Ceres would refuse only in its log are an exception in the caller's terms.
TEST(Solver, OptionsCeresRefusesAreExceptionsNotLogLines) {
  std::mt19937 random(10);
  PoseGraph graph = noisy_helix_graph(10, random);
  for (const auto& change : std::vector<std::function<void(SolverOptions&)>>{
           [](SolverOptions& o) { o.initial_trust_region_radius = 1e20; },
           [](SolverOptions& o) { o.function_tolerance = std::nan(""); },
           [](SolverOptions& o) { o.function_tolerance = -1.0; },
           [](SolverOptions& o) { o.reject_loop_chi2 = std::nan(""); },
           [](SolverOptions& o) { o.reject_loop_calibrated = -1.0; },
       }) {
    SolverOptions options;
    change(options);
    EXPECT_THROW(solve(graph, options), std::invalid_argument);
  }
}

}  // namespace
}  // namespace topomap::posegraph
