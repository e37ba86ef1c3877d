// Trajectories: the built-in loop closes; a KITTI file is converted to lidar poses re-based at --first.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <utility>

#include "tools/simulate/trajectory.hpp"

namespace topomap::simulate {
namespace {

const std::string kKitti00 = std::string(TOPOMAP_SHARED_DIR) + "/data/kitti/poses/00.txt";

TEST(BuiltinLoop, StartsAtTheIdentityMovesAtEightMetresPerSecondAndCloses) {
  const io::Poses loop = builtin_loop_trajectory(1600);
  EXPECT_TRUE(loop.front().isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  const std::vector<double> distance = distance_along(loop);
  for (std::size_t i = 1; i < loop.size(); ++i) ASSERT_NEAR(distance[i] - distance[i - 1], 0.8, 0.01) << i;
  // One lap is 606 m = 757 frames: the vehicle comes back to its start, heading the same way.
  std::size_t nearest = 600;
  for (std::size_t i = 600; i < 900; ++i) {
    if (loop[i].translation().norm() < loop[nearest].translation().norm()) nearest = i;
  }
  EXPECT_LT(loop[nearest].translation().norm(), 0.5);
  EXPECT_GT(loop[nearest].linear().col(0).x(), 0.99);
  // Half a lap later it is far away.
  EXPECT_GT(loop[378].translation().norm(), 50.0);
}

TEST(Calibration, IsKittiSequence00sNonIdentityLidarToCamera) {
  const io::Calibration calib = kitti00_calibration();
  EXPECT_FALSE(calib.T_cam0_velo.isApprox(Eigen::Isometry3d::Identity(), 1e-3));
  // Lidar x (forward) is camera z (forward), lidar y (left) is camera -x, lidar z (up) is camera -y.
  const Eigen::Matrix3d R = calib.T_cam0_velo.linear();
  EXPECT_NEAR(R(2, 0), 1.0, 1e-3);
  EXPECT_NEAR(R(0, 1), -1.0, 1e-3);
  EXPECT_NEAR(R(1, 2), -1.0, 1e-3);
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-6);
  EXPECT_NEAR(calib.P[0](0, 0), 718.856, 1e-9);
}

TEST(KittiTrajectory, ReadsKitti00AsLidarPosesRebasedAtTheFirstFrame) {
  if (!std::filesystem::exists(kKitti00)) GTEST_SKIP() << kKitti00 << " not found (../shared absent)";
  const io::Calibration calib = kitti00_calibration();
  const io::Poses poses = kitti_trajectory(kKitti00, calib.T_cam0_velo, 100, 50);
  ASSERT_EQ(poses.size(), 50u);
  EXPECT_TRUE(poses.front().isApprox(Eigen::Isometry3d::Identity(), 1e-9));
  // A car drives forward along its lidar's x axis (y left, z up): each step, seen from the earlier pose,
  // points ahead, off the axis by no more than a turning car's sideslip at the sensor (< 15 deg).
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const Eigen::Vector3d step = (poses[i].inverse() * poses[i + 1]).translation();
    ASSERT_GT(step.x(), 0.3) << "frame " << 100 + i;
    EXPECT_LT(std::abs(step.y()), 0.27 * step.x()) << "frame " << 100 + i;
    EXPECT_LT(std::abs(step.z()), 0.1 * step.x()) << "frame " << 100 + i;
  }
  // Same relative motion as the camera poses, conjugated by Tr.
  const io::Poses cam = io::read_kitti_poses(kKitti00);
  const Eigen::Isometry3d cam_step = cam[100].inverse() * cam[110];
  const Eigen::Isometry3d lidar_step = calib.T_cam0_velo * poses[10] * calib.T_cam0_velo.inverse();
  EXPECT_LT((cam_step.matrix() - lidar_step.matrix()).norm(), 1e-4);
}

TEST(KittiTrajectory, Kitti00RevisitsFrame113Within5mAroundFrames1559To1641) {
  if (!std::filesystem::exists(kKitti00)) GTEST_SKIP() << kKitti00 << " not found (../shared absent)";
  const io::Poses poses = kitti_trajectory(kKitti00, kitti00_calibration().T_cam0_velo, 0, 1700);
  double nearest = 1e9;
  for (std::size_t i = 1559; i <= 1641; ++i) {
    nearest = std::min(nearest, (poses[i].translation() - poses[113].translation()).norm());
  }
  EXPECT_LT(nearest, 5.0);
}

TEST(KittiTrajectory, TooFewPosesIsAnErrorNamingTheFile) {
  if (!std::filesystem::exists(kKitti00)) GTEST_SKIP() << kKitti00 << " not found (../shared absent)";
  try {
    kitti_trajectory(kKitti00, kitti00_calibration().T_cam0_velo, 4500, 100);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("00.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4541"), std::string::npos) << e.what();
  }
}

TEST(KittiTrajectory, AFirstFrameNearTheLargestCountDoesNotWrapAround) {
  if (!std::filesystem::exists(kKitti00)) GTEST_SKIP() << kKitti00 << " not found (../shared absent)";
  const std::size_t huge = std::numeric_limits<std::size_t>::max();
  for (const auto& [first, frames] :
       {std::pair<std::size_t, std::size_t>{huge, 1}, {1, huge}, {huge, huge}}) {
    try {
      kitti_trajectory(kKitti00, kitti00_calibration().T_cam0_velo, first, frames);
      FAIL() << "expected an error for first " << first << ", frames " << frames;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("4541"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace topomap::simulate
