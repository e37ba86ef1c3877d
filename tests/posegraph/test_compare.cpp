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
