// The simulated odometry drifts like a real one (about 1 % of distance), deterministically per seed.
#include <gtest/gtest.h>

#include <filesystem>

#include "tools/simulate/odometry_drift.hpp"
#include "tools/simulate/trajectory.hpp"

namespace topomap::simulate {
namespace {

TEST(OdometryDrift, TruthAgainstItselfHasNoDrift) {
  const io::Poses loop = builtin_loop_trajectory(1500);
  const DriftFigures figures = kitti_drift(loop, loop);
  EXPECT_GT(figures.segments, 100u);
  EXPECT_NEAR(figures.translation_percent, 0.0, 1e-9);
  EXPECT_NEAR(figures.rotation_deg_per_m, 0.0, 1e-9);
}

TEST(OdometryDrift, ScaleErrorOnAStraightRoadShowsAsThatPercentage) {
  io::Poses straight(1200, Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < straight.size(); ++i)
    straight[i].translation().x() = 0.8 * static_cast<double>(i);
  DriftModel pure_scale;
  pure_scale.yaw_bias = pure_scale.translation_noise = pure_scale.yaw_noise = pure_scale.tilt_noise = 0.0;
  const DriftFigures figures = kitti_drift(straight, simulate_odometry(straight, pure_scale, 5));
  // The bias is 1 % times a factor in [0.7, 1.3].
  EXPECT_GT(figures.translation_percent, 0.7 - 1e-6);
  EXPECT_LT(figures.translation_percent, 1.3 + 1e-6);
  EXPECT_NEAR(figures.rotation_deg_per_m, 0.0, 1e-9);
}

TEST(OdometryDrift, DefaultModelDriftsAboutOnePercentAndACorrespondingHeading) {
  const io::Poses loop = builtin_loop_trajectory(1500);
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const io::Poses odometry = simulate_odometry(loop, DriftModel{}, seed);
    ASSERT_EQ(odometry.size(), loop.size());
    EXPECT_TRUE(odometry.front().isApprox(loop.front(), 1e-12));
    const DriftFigures figures = kitti_drift(loop, odometry);
    EXPECT_GT(figures.translation_percent, 0.4) << "seed " << seed;
    EXPECT_LT(figures.translation_percent, 2.0) << "seed " << seed;
    EXPECT_GT(figures.rotation_deg_per_m, 0.0005) << "seed " << seed;
    EXPECT_LT(figures.rotation_deg_per_m, 0.01) << "seed " << seed;
    // The end drifts by metres after 1.2 km, not centimetres and not hundreds of metres.
    const double end_error = (odometry.back().translation() - loop.back().translation()).norm();
    EXPECT_GT(end_error, 1.0) << "seed " << seed;
    EXPECT_LT(end_error, 60.0) << "seed " << seed;
  }
}

TEST(OdometryDrift, DeterministicPerSeed) {
  const io::Poses loop = builtin_loop_trajectory(300);
  const io::Poses a = simulate_odometry(loop, DriftModel{}, 9);
  const io::Poses b = simulate_odometry(loop, DriftModel{}, 9);
  const io::Poses c = simulate_odometry(loop, DriftModel{}, 10);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].matrix(), b[i].matrix()) << i;
  EXPECT_GT((a.back().translation() - c.back().translation()).norm(), 1e-3);
}

TEST(OdometryDrift, OnKitti00ItIsAboutOnePercent) {
  const std::string path = std::string(TOPOMAP_SHARED_DIR) + "/data/kitti/poses/00.txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (../shared absent)";
  const io::Poses truth = kitti_trajectory(path, kitti00_calibration().T_cam0_velo, 0, 1700);
  const DriftFigures figures = kitti_drift(truth, simulate_odometry(truth, DriftModel{}, 1));
  EXPECT_GT(figures.translation_percent, 0.4);
  EXPECT_LT(figures.translation_percent, 2.0);
}

}  // namespace
}  // namespace topomap::simulate
