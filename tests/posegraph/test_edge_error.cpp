#include "posegraph/edge_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "posegraph/information.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d& t, const Eigen::AngleAxisd& r) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = r.toRotationMatrix();
  T.translation() = t;
  return T;
}

TEST(EdgeError, Se3ErrorIsTranslationAndVecOfQuaternion) {
  // X_i = I, X_j = (rotation 0.3 rad about z, t = (1, 2, 3)), Z = I: delta = X_j.
  PoseGraph graph;
  graph.add_node(0, Eigen::Isometry3d::Identity());
  graph.add_node(1, pose({1, 2, 3}, Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
  Matrix6d omega = Matrix6d::Identity();
  omega(0, 5) = omega(5, 0) = 0.5;
  graph.add_odometry_edge(0, 1, Eigen::Isometry3d::Identity(), omega);
  const Vector6d e = edge_error(graph, graph.edges()[0]);
  EXPECT_TRUE(e.head<3>().isApprox(Eigen::Vector3d(1, 2, 3), 1e-12));
  EXPECT_NEAR(e(3), 0.0, 1e-12);
  EXPECT_NEAR(e(4), 0.0, 1e-12);
  EXPECT_NEAR(e(5), std::sin(0.15), 1e-12);
  // By hand: 1 + 4 + 9 + sin^2(0.15) + 2 * 0.5 * 1 * sin(0.15).
  const double s = std::sin(0.15);
  EXPECT_NEAR(edge_chi2(graph, graph.edges()[0]), 14.0 + s * s + s, 1e-12);
}

TEST(EdgeError, Se3ErrorIsTakenInTheMeasurementFrame) {
  // delta = Z^-1 X_i^-1 X_j: with X_i rotated by 90 deg about z the world offset (0, 1, 0) is (1, 0, 0)
  // in frame i, and Z = rotation 90 deg about z with no translation sees it as (0, -1, 0).
  PoseGraph graph;
  const Eigen::AngleAxisd quarter(M_PI / 2, Eigen::Vector3d::UnitZ());
  graph.add_node(0, pose({0, 0, 0}, quarter));
  graph.add_node(1, pose({0, 1, 0}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ())));
  graph.add_odometry_edge(0, 1, pose({0, 0, 0}, quarter), Matrix6d::Identity());
  const Vector6d e = edge_error(graph, graph.edges()[0]);
  EXPECT_TRUE(e.head<3>().isApprox(Eigen::Vector3d(0, -1, 0), 1e-12)) << e.transpose();
  EXPECT_NEAR(e.tail<3>().norm(), 0.0, 1e-12);
}

TEST(EdgeError, QuaternionSignIsChosenWithPositiveW) {
  // A residual rotation of 350 deg is -10 deg: the error must be small.
  PoseGraph graph;
  graph.add_node(0, Eigen::Isometry3d::Identity());
  graph.add_node(1, pose({0, 0, 0}, Eigen::AngleAxisd(350.0 * M_PI / 180.0, Eigen::Vector3d::UnitX())));
  graph.add_odometry_edge(0, 1, Eigen::Isometry3d::Identity(), Matrix6d::Identity());
  const Vector6d e = edge_error(graph, graph.edges()[0]);
  EXPECT_NEAR(e(3), -std::sin(5.0 * M_PI / 180.0), 1e-12);
}

TEST(EdgeError, Se2ErrorWrapsTheAngle) {
  PoseGraph graph(Dimension::kSE2);
  graph.add_node(0, planar_pose(0, 0, 3.0));
  graph.add_node(1, planar_pose(1, 0, -3.0));
  Eigen::Matrix3d omega;
  omega << 2.0, 0.5, 0.1, 0.5, 1.0, 0.0, 0.1, 0.0, 4.0;
  graph.add_odometry_edge(0, 1, planar_pose(0, 0, 0.2), embed_se2_information(omega));
  const Vector6d e = edge_error(graph, graph.edges()[0]);
  // Relative yaw -6 rad = 0.2832 rad; minus 0.2. Translation: R(-3) (1, 0) then R(-0.2).
  const Eigen::Vector2d xy = Eigen::Rotation2Dd(-3.2) * Eigen::Vector2d(1, 0);
  const double yaw = -6.0 + 2 * M_PI - 0.2;
  EXPECT_NEAR(e(0), xy.x(), 1e-12);
  EXPECT_NEAR(e(1), xy.y(), 1e-12);
  EXPECT_NEAR(e(5), yaw, 1e-12);
  const Eigen::Vector3d e3(xy.x(), xy.y(), yaw);
  EXPECT_NEAR(edge_chi2(graph, graph.edges()[0]), e3.dot(omega * e3), 1e-12);
}

TEST(RobustLoss, MatchesItsFormulas) {
  EXPECT_EQ(robust_loss(RobustLoss::none(), 9.0), 9.0);
  EXPECT_EQ(robust_loss(RobustLoss::huber(2.0), 3.0), 3.0);
  EXPECT_NEAR(robust_loss(RobustLoss::huber(2.0), 9.0), 2.0 * 2.0 * 3.0 - 4.0, 1e-12);
  EXPECT_NEAR(robust_loss(RobustLoss::cauchy(2.0), 9.0), 4.0 * std::log(1.0 + 9.0 / 4.0), 1e-12);
}

TEST(Chi2, SumsEdgesAndRobustObjectiveAppliesLosses) {
  PoseGraph graph;
  graph.add_node(0, Eigen::Isometry3d::Identity());
  graph.add_node(1, pose({3, 0, 0}, Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ())));
  graph.add_odometry_edge(0, 1, Eigen::Isometry3d::Identity(), Matrix6d::Identity());
  graph.add_loop_edge(1, 0, Eigen::Isometry3d::Identity(), Matrix6d::Identity(), RobustLoss::cauchy(1.0));
  EXPECT_NEAR(chi2(graph), 18.0, 1e-12);
  EXPECT_NEAR(robust_objective(graph), 9.0 + std::log(10.0), 1e-12);
}

}  // namespace
}  // namespace topomap::posegraph
