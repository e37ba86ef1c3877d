#include "posegraph/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "posegraph/edge_error.hpp"

namespace topomap::posegraph {
namespace {

PoseGraph line(int count) {
  PoseGraph graph;
  for (int i = 0; i < count; ++i)
    graph.add_node(i, Eigen::Isometry3d(Eigen::Translation3d(i, 0.1 * i * i, 0)));
  for (int i = 0; i + 1 < count; ++i) {
    graph.add_odometry_edge(i, i + 1, graph.pose(i).inverse() * graph.pose(i + 1), Matrix6d::Identity());
  }
  return graph;
}

TEST(PoseDistance, MeasuresSharedNodesAsTheyAre) {
  PoseGraph a = line(5), b = line(5);
  Eigen::Isometry3d moved = b.pose(4);
  moved.translation().y() += 2.0;
  moved.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  b.set_pose(4, moved);
  const PoseDistance d = pose_distance(a, b);
  EXPECT_FALSE(d.aligned);
  EXPECT_EQ(d.nodes, 5u);
  EXPECT_NEAR(d.max_translation, 2.0, 1e-12);
  EXPECT_NEAR(d.rms_translation, std::sqrt(4.0 / 5.0), 1e-12);
  EXPECT_NEAR(d.max_rotation, 0.1, 1e-12);
  EXPECT_THROW(pose_distance(a, PoseGraph()), std::invalid_argument);
}

TEST(PoseDistance, AlignmentRemovesARigidMotion) {
  PoseGraph a = line(6), b = line(6);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.3, 1).normalized()).toRotationMatrix();
  motion.translation() = Eigen::Vector3d(5, -3, 2);
  for (const Node& node : a.nodes()) b.set_pose(node.id, motion * node.T_world_node);
  EXPECT_GT(pose_distance(a, b).rms_translation, 1.0);
  const PoseDistance aligned = pose_distance(a, b, true);
  EXPECT_TRUE(aligned.aligned);
  EXPECT_LT(aligned.max_translation, 1e-9);
  EXPECT_LT(aligned.max_rotation, 1e-9);
}

TEST(Chi2WithPosesOf, EvaluatesOneGraphsEdgesAtAnothersPoses) {
  const PoseGraph graph = line(4);
  EXPECT_NEAR(chi2(graph), 0.0, 1e-20);
  PoseGraph other = line(4);
  Eigen::Isometry3d moved = other.pose(3);
  moved.translation().z() += 0.5;
  other.set_pose(3, moved);
  EXPECT_NEAR(chi2_with_poses_of(graph, other), 0.25, 1e-12);
  EXPECT_NEAR(chi2(graph), 0.0, 1e-20);  // graph itself unchanged
}

}  // namespace
}  // namespace topomap::posegraph

namespace topomap::posegraph {
namespace {

// Issue 12: --compare of graphs that are not the same graph is refused, not a partial comparison.
TEST(PoseDistance, RefusesAnotherDimensionOrOtherNodes) {
  const PoseGraph a = line(5);
  PoseGraph planar(Dimension::kSE2);
  for (int i = 0; i < 5; ++i) planar.add_node(i, a.pose(i));
  EXPECT_EQ(comparability_problem(a, planar, "A", "B"), "A is an SE(3) graph and B an SE(2) graph");
  EXPECT_THROW(pose_distance(a, planar), std::invalid_argument);
  const PoseGraph shorter = line(4);
  EXPECT_EQ(comparability_problem(a, shorter, "A", "B"), "node 4 of A is not in B (A has 5 nodes, B 4)");
  EXPECT_EQ(comparability_problem(shorter, a, "A", "B"), "node 4 of B is not in A (A has 4 nodes, B 5)");
  EXPECT_THROW(pose_distance(a, shorter), std::invalid_argument);
  EXPECT_THROW(pose_distance(shorter, a, true), std::invalid_argument);
  EXPECT_EQ(comparability_problem(a, line(5)), "");
}

}  // namespace
}  // namespace topomap::posegraph
