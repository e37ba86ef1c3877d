// Connected components and their gauge: a graph in several pieces is solved with one held node per piece,
// so that no piece is left free to drift (a singular system) and each stays where its file put it.
#include "posegraph/components.hpp"

#include <gtest/gtest.h>

#include "posegraph/solver.hpp"

namespace topomap::posegraph {
namespace {

Eigen::Isometry3d at(double x, double y) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, 0));
}

/// A chain of `count` nodes from id `first`, placed at (x0 + i + 0.3 sin(i), 0) but measured 1 m apart.
void add_chain(PoseGraph& graph, NodeId first, int count, double x0) {
  for (int i = 0; i < count; ++i) graph.add_node(first + i, at(x0 + i + 0.3 * std::sin(i), 0.0));
  for (int i = 0; i + 1 < count; ++i)
    graph.add_odometry_edge(first + i, first + i + 1, at(1, 0), Matrix6d::Identity());
}

TEST(Components, CountsPiecesInNodeOrderAndIsolatedNodes) {
  PoseGraph graph;
  add_chain(graph, 0, 4, 0.0);
  add_chain(graph, 10, 3, 50.0);
  graph.add_node(99, at(7, 7));  // joined to nothing
  const Components c = connected_components(graph);
  ASSERT_EQ(c.count(), 3u);
  EXPECT_EQ(c.sizes, (std::vector<std::size_t>{4, 3, 1}));
  EXPECT_EQ(c.component[0], 0u);
  EXPECT_EQ(c.component[4], 1u);
  EXPECT_EQ(c.component[7], 2u);
  // A loop joining them makes one piece, unless it is left out.
  graph.add_loop_edge(2, 11, at(0, 1), Matrix6d::Identity(), RobustLoss::none());
  EXPECT_EQ(connected_components(graph).count(), 2u);
  std::vector<bool> use(graph.edges().size(), true);
  use.back() = false;
  EXPECT_EQ(connected_components(graph, use).count(), 3u);
}

TEST(Components, GaugeIsTheFixedNodesAndTheFirstNodeOfEachPieceWithout) {
  PoseGraph graph;
  add_chain(graph, 0, 4, 0.0);
  add_chain(graph, 10, 3, 50.0);
  EXPECT_EQ(gauge_nodes(graph), (std::vector<bool>{true, false, false, false, true, false, false}));
  graph.set_fixed(12, true);  // the second piece's gauge is now its fixed node
  EXPECT_EQ(gauge_nodes(graph), (std::vector<bool>{true, false, false, false, false, false, true}));
}

TEST(Components, EachPieceIsSolvedAboutItsOwnGauge) {
  PoseGraph graph;
  add_chain(graph, 0, 6, 0.0);
  add_chain(graph, 100, 6, 50.0);
  const SolveSummary summary = solve(graph);
  EXPECT_TRUE(summary.usable) << summary.message;
  EXPECT_TRUE(summary.converged) << summary.message;
  EXPECT_EQ(summary.components, 2u);
  EXPECT_LT(summary.chi2_final, 1e-12);
  for (int i = 0; i < 6; ++i) {
    // Without a gauge of its own the second chain would be free (or held by nothing at all).
    EXPECT_NEAR(graph.pose(i).translation().x(), i, 1e-6);
    EXPECT_NEAR(graph.pose(100 + i).translation().x(), 50.0 + i, 1e-6);
  }
}

TEST(Components, EmptyGraphIsNotUsable) {
  PoseGraph empty;
  const SolveSummary summary = solve(empty);
  EXPECT_FALSE(summary.usable);
  EXPECT_FALSE(summary.converged);
  EXPECT_EQ(summary.components, 0u);
  EXPECT_NE(summary.message.find("empty"), std::string::npos) << summary.message;
  PoseGraph lone;  // nodes but no edges: nothing to optimise, nothing wrong
  lone.add_node(3, at(1, 2));
  EXPECT_TRUE(solve(lone).converged);
}

}  // namespace
}  // namespace topomap::posegraph
