// The pairwise-consistency loop gate (issue 12, perceptual aliasing): a false loop that says "the same
// place" between two nodes that are close has a chi2 small at any solution, so a chi2 gate keeps it, but it
// contradicts the odometry between its ends, or the true loops beside it, by far more than their noise.
#include "posegraph/consistency_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "posegraph/loop_cycles.hpp"
#include "posegraph/max_consistent_set.hpp"
#include "posegraph/odometry_chain.hpp"
#include "posegraph/se2.hpp"
#include "posegraph/solver.hpp"

namespace topomap::posegraph {
namespace {

/// Two laps of a 60-node circle of radius 10 m (lap 2 0.5 m outside lap 1), odometry and loops with
/// real noise 5 mm and `yaw_noise` (0.5 mrad) while the information says 0.3 m and 0.03 rad (it
/// understates the accuracy 60 times, as the benchmark graphs' do), and a true loop from every second
/// node of lap 2 to its neighbour in lap 1. In 2D (SE(2)) or, lifted, in 3D.
PoseGraph two_laps(unsigned seed, Dimension dimension, double yaw_noise = 0.0005) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Matrix6d information = Matrix6d::Zero();
  if (dimension == Dimension::kSE2) {
    information.diagonal() << 11.1, 11.1, 0, 0, 0, 1111;  // 0.3 m, 0.03 rad
  } else {
    information.diagonal() << 11.1, 11.1, 11.1, 4444, 4444, 4444;  // 0.3 m, vec(q) 0.015 (0.03 rad)
  }
  const int lap = 60;
  std::vector<Eigen::Isometry3d> truth;
  for (int i = 0; i < 2 * lap; ++i) {
    const double a = 2 * M_PI * i / lap, r = i < lap ? 10.0 : 10.5;
    truth.push_back(planar_pose(r * std::cos(a), r * std::sin(a), a + M_PI / 2));
  }
  auto noisy = [&](const Eigen::Isometry3d& T) {
    return T * planar_pose(0.005 * noise(random), 0.005 * noise(random), yaw_noise * noise(random));
  };
  PoseGraph graph(dimension);
  graph.add_node(0, truth[0]);
  for (int i = 1; i < 2 * lap; ++i) {
    const Eigen::Isometry3d step = noisy(truth[i - 1].inverse() * truth[i]);
    graph.add_node(i, graph.pose(i - 1) * step);
    graph.add_odometry_edge(i - 1, i, step, information);
  }
  for (int i = lap; i < 2 * lap; i += 2) {
    graph.add_loop_edge(i - lap, i, noisy(truth[i - lap].inverse() * truth[i]), information,
                        RobustLoss::cauchy(1.0));
  }
  return graph;
}

/// The threshold of the benchmark (docs/benchmarks.md), the same for every graph.
constexpr double kThreshold = 300.0;

TEST(ConsistencyGate, ChainCovarianceOfTwoStepsIsTheirPropagatedSum) {
  // Two steps of 1 m along x, each with variance only in yaw: the yaw of the first step moves the second
  // node sideways by 1 m x the angle, so the relative pose's y variance is the first step's yaw variance.
  PoseGraph graph(Dimension::kSE3);
  for (int i = 0; i < 3; ++i) graph.add_node(i, planar_pose(i, 0, 0));
  Matrix6d information = Matrix6d::Identity() * 1e12;
  information(5, 5) = 4.0 / 0.01;  // vec(q) = theta / 2: theta variance 0.01 rad^2
  graph.add_odometry_edge(0, 1, planar_pose(1, 0, 0), information);
  graph.add_odometry_edge(1, 2, planar_pose(1, 0, 0), information);
  const OdometryChain chain(graph);
  const Matrix6d covariance = chain.relative_covariance(0, 2);
  EXPECT_NEAR(covariance(5, 5), 0.02, 1e-9);  // two yaw variances
  EXPECT_NEAR(covariance(1, 1), 0.01, 1e-9);  // the first yaw times the 1 m lever arm
  EXPECT_NEAR(covariance(1, 5), 0.01, 1e-9);  // y = +theta x 1 m
  EXPECT_TRUE(chain.relative(0, 2).isApprox(planar_pose(2, 0, 0)));
  EXPECT_NEAR(chain.relative_covariance(2, 0)(5, 5), 0.02, 1e-9);
}

TEST(ConsistencyGate, KeepsEveryTrueLoopOfACleanGraph) {
  for (const Dimension dimension : {Dimension::kSE2, Dimension::kSE3}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const PoseGraph graph = two_laps(seed, dimension, seed % 2 ? 0.0005 : 0.01);
      ConsistencyOptions options;
      options.threshold = kThreshold;
      const ConsistencyResult result = consistent_loops(graph, options);
      EXPECT_TRUE(result.rejected.empty())
          << "seed " << seed << ": " << result.rejected.size() << " rejected";
      EXPECT_EQ(result.loops_tested, 30u);
      EXPECT_GT(result.pairs_tested, 100u);
      EXPECT_EQ(result.greedy_components, 0u);
    }
  }
}

TEST(ConsistencyGate, RejectsANearIdentityFalseLoopThatTheChi2GateKeeps) {
  for (const Dimension dimension : {Dimension::kSE2, Dimension::kSE3}) {
    PoseGraph graph = two_laps(7, dimension);
    // "The same place" between nodes 20 and 21, 1.05 m apart: chi2 about 1.05^2 x 11.1 = 12 at any
    // solution, inside a chi2 gate of 100, but 200 sigma of the odometry's real noise.
    const std::size_t false_loop = graph.edges().size();
    graph.add_loop_edge(20, 21, Eigen::Isometry3d::Identity(), graph.edges()[0].information,
                        RobustLoss::cauchy(1.0));
    SolverOptions chi2_gate;
    chi2_gate.reject_loop_chi2 = 100.0;
    PoseGraph with_chi2_gate = graph;
    const SolveSummary kept = solve(with_chi2_gate, chi2_gate);
    ASSERT_TRUE(kept.usable && kept.converged) << kept.message;
    EXPECT_TRUE(kept.rejected_edges.empty());

    SolverOptions consistency = chi2_gate;
    consistency.reject_inconsistent = kThreshold;
    const SolveSummary summary = solve(graph, consistency);
    ASSERT_TRUE(summary.usable && summary.converged) << summary.message;
    EXPECT_EQ(summary.inconsistent_edges, std::vector<std::size_t>{false_loop});
    EXPECT_EQ(summary.rejected_edges, std::vector<std::size_t>{false_loop});
  }
}

TEST(ConsistencyGate, PairTestRejectsAnAliasOnARevisitThatTheChainTestCannotSee) {
  // Odometry yaw noise 10 mrad a step: over a lap the chain drifts by metres, so a loop against it says
  // little, while two loops a few steps apart still pin each other.
  PoseGraph graph = two_laps(11, Dimension::kSE2, 0.01);
  // Lap 2's node 95 said to be lap 1's node 37 (true neighbour: 35), 2.1 m away: the chain between them is
  // 58 steps long, but the true loops 34-94 and 36-96 close the cycle through two steps each.
  const std::size_t false_loop = graph.edges().size();
  graph.add_loop_edge(37, 95, Eigen::Isometry3d::Identity(), graph.edges()[0].information,
                      RobustLoss::cauchy(1.0));
  const OdometryChain chain(graph);
  const std::vector<LoopEnds> loops = loop_ends(graph);
  ASSERT_EQ(loops.back().edge, false_loop);
  ConsistencyOptions options;
  options.threshold = kThreshold;
  const ConsistencyResult result = consistent_loops(graph, options);
  EXPECT_LT(loop_chain_chi2(chain, loops.back(), graph.dimension(), result.scale), kThreshold)
      << "the chain test alone would keep it";
  EXPECT_EQ(result.rejected, std::vector<std::size_t>{false_loop});
  EXPECT_EQ(result.chain_rejected, 0u);
  EXPECT_GT(result.pairs_inconsistent, 0u);
}

// sphere2500's survivor (docs/benchmarks.md): a near-identity false loop two steps apart whose cycle chi2 is
// small because the graph's fitted noise is large. Whatever the chi2, "the same place" contradicts a chain
// that travelled 1.05 m in two steps by more than half of it; a true loop over the same steps does not.
TEST(ConsistencyGate, ALoopThatContradictsAShortChainByHalfItsLengthIsRejectedWhateverItsChi2) {
  for (const Dimension dimension : {Dimension::kSE2, Dimension::kSE3}) {
    PoseGraph graph = two_laps(3, dimension);
    graph.add_loop_edge(10, 12, graph.pose(10).inverse() * graph.pose(12), graph.edges()[0].information,
                        RobustLoss::cauchy(1.0));
    const std::size_t false_loop = graph.edges().size();
    graph.add_loop_edge(20, 22, Eigen::Isometry3d::Identity(), graph.edges()[0].information,
                        RobustLoss::cauchy(1.0));
    ConsistencyOptions options;
    options.threshold = 1e9;  // no chi2 test rejects anything: the rule alone decides
    const ConsistencyResult result = consistent_loops(graph, options);
    EXPECT_EQ(result.rejected, std::vector<std::size_t>{false_loop});
    EXPECT_EQ(result.disagreement_rejected, 1u);
    EXPECT_EQ(result.chain_rejected, 1u);
    // Two steps of 1.05 m: disagreeing by 2.1 m is 1.0 of the chain, kept at a limit of 1.01, rejected at
    // 0.99; 0 turns the rule off.
    options.max_chain_disagreement = 1.01;
    EXPECT_TRUE(consistent_loops(graph, options).rejected.empty());
    options.max_chain_disagreement = 0.99;
    EXPECT_EQ(consistent_loops(graph, options).rejected, std::vector<std::size_t>{false_loop});
    options.max_chain_disagreement = 0.0;
    EXPECT_TRUE(consistent_loops(graph, options).rejected.empty());
  }
}

TEST(ConsistencyGate, RefusesBadOptions) {
  const PoseGraph graph = two_laps(1, Dimension::kSE2);
  for (const double threshold : {-1.0, std::nan(""), HUGE_VAL}) {
    ConsistencyOptions options;
    options.threshold = threshold;
    EXPECT_THROW(consistent_loops(graph, options), std::invalid_argument) << threshold;
  }
  ConsistencyOptions options;
  options.threshold = kThreshold;
  options.window = 0;
  EXPECT_THROW(consistent_loops(graph, options), std::invalid_argument);
  for (const double fraction : {-0.5, std::nan(""), HUGE_VAL}) {
    options = {};
    options.threshold = kThreshold;
    options.max_chain_disagreement = fraction;
    EXPECT_THROW(consistent_loops(graph, options), std::invalid_argument) << fraction;
  }
  PoseGraph copy = graph;
  SolverOptions solver;
  solver.reject_inconsistent = -1.0;
  EXPECT_THROW(solve(copy, solver), std::invalid_argument);
  solver.reject_inconsistent = 1.0;
  solver.consistency_window = 0;
  EXPECT_THROW(solve(copy, solver), std::invalid_argument);
}

TEST(MaxConsistentSet, CoversAreMinimalOnSmallGraphs) {
  using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;
  // A star (a false loop inconsistent with four true ones): its centre.
  EXPECT_EQ(vertex_cover(5, Pairs{{0, 1}, {0, 2}, {0, 3}, {0, 4}}, 40).vertices, std::vector<std::size_t>{0});
  // A path 0-1-2-3: two vertices, and a triangle: two.
  EXPECT_EQ(vertex_cover(4, Pairs{{0, 1}, {1, 2}, {2, 3}}, 40).vertices.size(), 2u);
  EXPECT_EQ(vertex_cover(3, Pairs{{0, 1}, {1, 2}, {0, 2}}, 40).vertices.size(), 2u);
  // On random graphs the exact search is never larger than greedy (highest degree first), and both cover
  // every pair.
  std::mt19937 random(5);
  for (int trial = 0; trial < 50; ++trial) {
    Pairs pairs;
    std::uniform_int_distribution<std::size_t> vertex(0, 15);
    for (int e = 0; e < 25; ++e) {
      const std::size_t u = vertex(random), v = vertex(random);
      if (u != v) pairs.emplace_back(u, v);
    }
    const VertexCover exact = vertex_cover(16, pairs, 40), greedy = vertex_cover(16, pairs, 0);
    EXPECT_EQ(exact.greedy_components, 0u);
    EXPECT_LE(exact.vertices.size(), greedy.vertices.size());
    for (const VertexCover* cover : {&exact, &greedy}) {
      for (const auto& [u, v] : pairs) {
        EXPECT_TRUE(std::binary_search(cover->vertices.begin(), cover->vertices.end(), u) ||
                    std::binary_search(cover->vertices.begin(), cover->vertices.end(), v));
      }
    }
  }
}

}  // namespace
}  // namespace topomap::posegraph
