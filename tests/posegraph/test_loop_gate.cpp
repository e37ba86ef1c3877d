// The loop gate: a false loop that claims "same place" between two nearby nodes (perceptual aliasing) has
// a chi2 small against a fixed threshold chosen in the information's units, but huge against the graph's
// own residual level; the calibrated gate rejects it.
#include "posegraph/loop_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "posegraph/edge_error.hpp"
#include "posegraph/solver.hpp"

namespace topomap::posegraph {
namespace {

Eigen::Isometry3d planar(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0);
  return T;
}

/// Two laps of a 60-node circle of radius 10 m (the second lap 0.5 m outside the first), odometry with
/// noise of sigma 1 cm and 1 mrad while the information says 10 cm and 10 mrad (it understates the
/// accuracy 10 times, as the benchmark graphs do), and a true loop from each node of lap 2 to its
/// neighbour in lap 1.
struct TwoLaps {
  PoseGraph graph;
  std::vector<Eigen::Isometry3d> truth;
};

TwoLaps two_laps(unsigned seed, RobustLoss loop_loss = RobustLoss::cauchy(1.0)) {
  TwoLaps laps;
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Matrix6d information = Matrix6d::Identity();
  information.diagonal() << 100, 100, 100, 1e4, 1e4, 1e4;  // 0.1 m, and vec(q) 0.01 (0.02 rad)
  const int lap = 60;
  for (int i = 0; i < 2 * lap; ++i) {
    const double a = 2 * M_PI * i / lap, r = i < lap ? 10.0 : 10.5;
    laps.truth.push_back(planar(r * std::cos(a), r * std::sin(a), a + M_PI / 2));
  }
  auto noisy = [&](const Eigen::Isometry3d& T) {
    Eigen::Isometry3d N = planar(0.01 * noise(random), 0.01 * noise(random), 0.001 * noise(random));
    return T * N;
  };
  laps.graph.add_node(0, laps.truth[0]);
  for (int i = 1; i < 2 * lap; ++i) {
    const Eigen::Isometry3d step = noisy(laps.truth[i - 1].inverse() * laps.truth[i]);
    laps.graph.add_node(i, laps.graph.pose(i - 1) * step);
    laps.graph.add_odometry_edge(i - 1, i, step, information);
  }
  for (int i = lap; i < 2 * lap; i += 2) {
    laps.graph.add_loop_edge(i - lap, i, noisy(laps.truth[i - lap].inverse() * laps.truth[i]), information,
                             loop_loss);
  }
  return laps;
}

TEST(LoopGate, ResidualLevelIsTheMedianOdometryChi2OverChi2sMedian) {
  TwoLaps laps = two_laps(1);
  SolverOptions options;
  solve(laps.graph, options);
  std::vector<double> odometry;
  for (const Edge& edge : laps.graph.edges()) {
    if (edge.kind == EdgeKind::kOdometry) odometry.push_back(edge_chi2(laps.graph, edge));
  }
  std::nth_element(odometry.begin(), odometry.begin() + odometry.size() / 2, odometry.end());
  EXPECT_NEAR(residual_level(laps.graph, {}), odometry[odometry.size() / 2] / 5.348, 1e-15);
  // The information understates the noise 10 times in sigma: the level is about 1/100, not 1.
  EXPECT_LT(residual_level(laps.graph, {}), 0.05);
  // An exactly consistent graph has level 0 but the floor keeps its loops.
  PoseGraph exact;
  for (int i = 0; i < 8; ++i) exact.add_node(i, planar(i, 0, 0));
  for (int i = 0; i + 1 < 8; ++i) exact.add_odometry_edge(i, i + 1, planar(1, 0, 0), Matrix6d::Identity());
  EXPECT_EQ(residual_level(exact, {}), 1e-9);
}

TEST(LoopGate, CalibratedGateRejectsANearIdentityFalseLoopThatAFixedChi2Keeps) {
  for (const bool calibrated : {false, true}) {
    TwoLaps laps = two_laps(2);
    // The reference: least squares on the true edges, which is what the gate's last solve is.
    PoseGraph clean = two_laps(2, RobustLoss::none()).graph;
    solve(clean);
    // "The same place" between node 7 of lap 1 and node 67 of lap 2, 0.5 m apart: chi2 ~ 25 at the clean
    // solution, inside chi2 100 (10 sigma of the stated noise) but 100 sigma of the real one.
    const std::size_t false_loop = laps.graph.edges().size();
    laps.graph.add_loop_edge(7, 67, Eigen::Isometry3d::Identity(), laps.graph.edges()[0].information,
                             RobustLoss::cauchy(1.0));
    SolverOptions options;
    options.reject_loop_chi2 = 100.0;
    options.reject_loop_calibrated = calibrated ? 100.0 : 0.0;
    const SolveSummary summary = solve(laps.graph, options);
    ASSERT_TRUE(summary.usable && summary.converged) << summary.message;
    double worst = 0.0;
    for (const Node& node : clean.nodes()) {
      worst =
          std::max(worst, (laps.graph.pose(node.id).translation() - node.T_world_node.translation()).norm());
    }
    if (calibrated) {
      EXPECT_EQ(summary.rejected_edges, std::vector<std::size_t>{false_loop});
      EXPECT_LT(worst, 1e-4) << "calibrated gate: the clean solution";
    } else {
      // The fixed threshold keeps it, and least squares then gives it full weight: the failure of the
      // issue, a bend of centimetres in a graph whose odometry is good to a centimetre per lap.
      EXPECT_TRUE(summary.rejected_edges.empty());
      EXPECT_GT(worst, 0.01);
    }
  }
}

TEST(LoopGate, CalibratedGateRejectsExactlyAGrossFalseLoop) {
  TwoLaps laps = two_laps(3);
  PoseGraph clean = two_laps(3, RobustLoss::none()).graph;
  solve(clean);
  // A gross false loop, as confident as 100 true ones, bends the robust solution.
  laps.graph.add_loop_edge(10, 100, planar(8, -6, 2.0), laps.graph.edges()[0].information * 100.0,
                           RobustLoss::cauchy(1.0));
  SolverOptions options;
  options.reject_loop_calibrated = 100.0;
  const SolveSummary summary = solve(laps.graph, options);
  ASSERT_TRUE(summary.usable && summary.converged) << summary.message;
  EXPECT_EQ(summary.rejected_edges, std::vector<std::size_t>{laps.graph.edges().size() - 1});
  EXPECT_GE(summary.gate_rounds, 1);
  for (const Node& node : clean.nodes()) {
    EXPECT_LT((laps.graph.pose(node.id).translation() - node.T_world_node.translation()).norm(), 1e-4);
  }
}

}  // namespace
}  // namespace topomap::posegraph
