#include "posegraph/pose_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "posegraph/se2.hpp"

namespace topomap::posegraph {
namespace {

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

TEST(PoseGraph, StoresNodesAndEdgesInOrder) {
  PoseGraph graph;
  graph.add_node(7, translation(0, 0, 0));
  graph.add_node(3, translation(1, 0, 0));
  graph.add_odometry_edge(7, 3, translation(1, 0, 0), Matrix6d::Identity());
  graph.add_loop_edge(3, 7, translation(-1, 0, 0), Matrix6d::Identity(), RobustLoss::cauchy(2.0));
  ASSERT_EQ(graph.nodes().size(), 2u);
  EXPECT_EQ(graph.nodes()[1].id, 3);
  EXPECT_EQ(graph.index_of(3), 1u);
  EXPECT_EQ(graph.pose(3).translation().x(), 1.0);
  ASSERT_EQ(graph.edges().size(), 2u);
  EXPECT_EQ(graph.edges()[1].kind, EdgeKind::kLoop);
  EXPECT_EQ(graph.edges()[1].loss.type, RobustLoss::Type::kCauchy);
  EXPECT_EQ(graph.edges()[1].loss.scale, 2.0);
}

TEST(PoseGraph, OdometryEdgesNeverCarryALoss) {
  PoseGraph graph;
  graph.add_node(0, translation(0, 0, 0));
  graph.add_node(1, translation(1, 0, 0));
  graph.add_edge(
      {0, 1, translation(1, 0, 0), Matrix6d::Identity(), EdgeKind::kOdometry, RobustLoss::huber(1)});
  EXPECT_EQ(graph.edges()[0].loss.type, RobustLoss::Type::kNone);
}

TEST(PoseGraph, GaugeIsFirstNodeUnlessSomeAreFixed) {
  PoseGraph graph;
  graph.add_node(5, translation(0, 0, 0));
  graph.add_node(6, translation(1, 0, 0));
  graph.add_node(7, translation(2, 0, 0));
  EXPECT_TRUE(graph.is_held(0));
  EXPECT_FALSE(graph.is_held(1));
  graph.set_fixed(7, true);
  EXPECT_FALSE(graph.is_held(0));
  EXPECT_TRUE(graph.is_held(2));
  graph.set_fixed(7, false);
  EXPECT_TRUE(graph.is_held(0));
}

TEST(PoseGraph, RejectsBadInput) {
  PoseGraph graph;
  graph.add_node(0, translation(0, 0, 0));
  graph.add_node(1, translation(1, 0, 0));
  EXPECT_THROW(graph.add_node(1, translation(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(graph.add_node(2, translation(NAN, 0, 0)), std::invalid_argument);
  EXPECT_THROW(graph.add_odometry_edge(0, 9, translation(1, 0, 0), Matrix6d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(graph.add_odometry_edge(1, 1, translation(1, 0, 0), Matrix6d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(graph.add_odometry_edge(0, 1, translation(1, 0, 0), -Matrix6d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(graph.add_loop_edge(0, 1, translation(1, 0, 0), Matrix6d::Identity(), RobustLoss::cauchy(0.0)),
               std::invalid_argument);
  EXPECT_THROW(graph.pose(42), std::out_of_range);
  EXPECT_TRUE(graph.edges().empty());
}

TEST(PoseGraph, Se2GraphsKeepPosesPlanar) {
  PoseGraph graph(Dimension::kSE2);
  Eigen::Isometry3d tilted = planar_pose(1.0, 2.0, 0.5);
  tilted.translation().z() = 3.0;
  tilted.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  graph.add_node(0, tilted);
  EXPECT_EQ(graph.pose(0).translation().z(), 0.0);
  EXPECT_NEAR(yaw_of(graph.pose(0)), 0.5, 1e-12);
  EXPECT_TRUE(graph.pose(0).linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

}  // namespace
}  // namespace topomap::posegraph
