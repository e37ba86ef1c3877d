#include "posegraph/false_loops.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace topomap::posegraph {
namespace {

PoseGraph chain(int count) {
  PoseGraph graph;
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  step.translation().x() = 1.0;
  for (int i = 0; i < count; ++i) graph.add_node(i, Eigen::Isometry3d(Eigen::Translation3d(i, 0, 0)));
  for (int i = 0; i + 1 < count; ++i) graph.add_odometry_edge(i, i + 1, step, Matrix6d::Identity() * (i + 1));
  return graph;
}

TEST(FalseLoops, AddsTheFractionOfNewDistinctLoopEdges) {
  PoseGraph graph = chain(101);
  FalseLoopOptions options;
  options.fraction = 0.1;
  EXPECT_EQ(add_false_loops(graph, options), 10u);
  ASSERT_EQ(graph.edges().size(), 110u);
  std::set<std::pair<NodeId, NodeId>> pairs;
  for (std::size_t k = 100; k < 110; ++k) {
    const Edge& edge = graph.edges()[k];
    EXPECT_EQ(edge.kind, EdgeKind::kLoop);
    EXPECT_EQ(edge.loss.type, RobustLoss::Type::kCauchy);
    EXPECT_NE(edge.from, edge.to);
    EXPECT_GT(std::abs(edge.to - edge.from), 1);
    EXPECT_LE(edge.T_from_to.translation().cwiseAbs().maxCoeff(), 1.0);  // median edge length
    EXPECT_TRUE(pairs.insert({std::min(edge.from, edge.to), std::max(edge.from, edge.to)}).second);
  }
}

TEST(FalseLoops, SameSeedSameLoops) {
  PoseGraph a = chain(50), b = chain(50), c = chain(50);
  FalseLoopOptions options;
  options.fraction = 0.2;
  add_false_loops(a, options);
  add_false_loops(b, options);
  options.seed = 2;
  add_false_loops(c, options);
  EXPECT_EQ(a.edges().back().from, b.edges().back().from);
  EXPECT_TRUE(a.edges().back().T_from_to.isApprox(b.edges().back().T_from_to));
  EXPECT_FALSE(a.edges().back().T_from_to.isApprox(c.edges().back().T_from_to));
}

TEST(FalseLoops, RejectsTinyGraphsAndBadFractions) {
  PoseGraph tiny = chain(2);
  EXPECT_THROW(add_false_loops(tiny, {}), std::invalid_argument);
  PoseGraph graph = chain(10);
  FalseLoopOptions options;
  options.fraction = 1.5;
  EXPECT_THROW(add_false_loops(graph, options), std::invalid_argument);
  PoseGraph triangle = chain(3);  // 2 edges, 1 unjoined pair: asking for 2 loops must fail, not hang
  options.fraction = 1.0;
  EXPECT_THROW(add_false_loops(triangle, options), std::invalid_argument);
}

}  // namespace
}  // namespace topomap::posegraph

namespace topomap::posegraph {
namespace {

// Issue 12: perceptual aliasing, "the same place" between two random nodes.
TEST(FalseLoops, NearIdentityLoopsMeasureAlmostNoMotion) {
  PoseGraph graph = chain(101);
  FalseLoopOptions options;
  options.kind = FalseLoopKind::kNearIdentity;
  options.fraction = 0.2;
  ASSERT_EQ(add_false_loops(graph, options), 20u);
  for (std::size_t k = 100; k < graph.edges().size(); ++k) {
    const Edge& edge = graph.edges()[k];
    EXPECT_EQ(edge.kind, EdgeKind::kLoop);
    EXPECT_LE(edge.T_from_to.translation().cwiseAbs().maxCoeff(), 0.05 + 1e-12);  // 5 % of the median, 1 m
    EXPECT_LE(Eigen::AngleAxisd(edge.T_from_to.linear()).angle(), 0.05 + 1e-12);
    EXPECT_GT(std::abs(edge.to - edge.from), 1);
  }
  // The random kind with the same seed still draws what it drew before (the benchmarks' loops).
  PoseGraph random_kind = chain(101);
  options.kind = FalseLoopKind::kRandom;
  add_false_loops(random_kind, options);
  EXPECT_GT(random_kind.edges().back().T_from_to.translation().norm() +
                Eigen::AngleAxisd(random_kind.edges().back().T_from_to.linear()).angle(),
            0.1);
}

}  // namespace
}  // namespace topomap::posegraph
