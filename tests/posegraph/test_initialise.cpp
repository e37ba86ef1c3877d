#include "posegraph/initialise.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "posegraph/se2.hpp"

namespace topomap::posegraph {
namespace {

Edge edge(NodeId from, NodeId to, const Eigen::Isometry3d& T_from_to, EdgeKind kind) {
  return {from, to, T_from_to, Matrix6d::Identity(), kind, RobustLoss::none()};
}

TEST(ChainEdges, ComposesOdometryFromTheSmallestId) {
  const auto step = planar_pose(1.0, 0.0, M_PI / 2);
  const auto poses =
      chain_edges({edge(11, 12, step, EdgeKind::kOdometry), edge(10, 11, step, EdgeKind::kOdometry)});
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_TRUE(poses.at(10).isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(poses.at(11).isApprox(step));
  EXPECT_TRUE(poses.at(12).isApprox(step * step));
  EXPECT_NEAR(poses.at(12).translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(poses.at(12).translation().y(), 1.0, 1e-12);
}

TEST(ChainEdges, PrefersOdometryChainsOverAShorterLoopPath) {
  const auto step = planar_pose(1.0, 0.0, 0.0);
  // A wrong loop from 0 to 3 reaches node 3 in one edge; odometry reaches it in three.
  const auto poses =
      chain_edges({edge(0, 3, planar_pose(50, 50, 1), EdgeKind::kLoop), edge(0, 1, step, EdgeKind::kOdometry),
                   edge(1, 2, step, EdgeKind::kOdometry), edge(2, 3, step, EdgeKind::kOdometry)});
  EXPECT_NEAR(poses.at(3).translation().x(), 3.0, 1e-12);
}

TEST(ChainEdges, FollowsEdgesBackwardsAndUsesLoopsWhenNeeded) {
  const auto step = planar_pose(2.0, 0.0, 0.3);
  // Node 5 is reached only through a loop edge stored as 5 -> 1.
  const auto poses = chain_edges({edge(1, 0, step, EdgeKind::kOdometry), edge(5, 1, step, EdgeKind::kLoop)});
  EXPECT_TRUE(poses.at(1).isApprox(step.inverse()));
  EXPECT_TRUE(poses.at(5).isApprox(step.inverse() * step.inverse()));
}

TEST(ChainEdges, DisconnectedNodesAreAnError) {
  const auto step = planar_pose(1.0, 0.0, 0.0);
  EXPECT_THROW(chain_edges({edge(0, 1, step, EdgeKind::kOdometry), edge(2, 3, step, EdgeKind::kOdometry)}),
               std::invalid_argument);
  EXPECT_TRUE(chain_edges({}).empty());
}

}  // namespace
}  // namespace topomap::posegraph
