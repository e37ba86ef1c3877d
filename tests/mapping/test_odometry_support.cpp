// The pieces of the ICP odometry on their own: the voxel-hash map's bounds and nearest-neighbour search,
// the adaptive threshold against injected noise, the KITTI drift metric on known errors, and the
// odometry configuration keys.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "mapping/config/config.hpp"
#include "mapping/odometry/adaptive_threshold.hpp"
#include "mapping/odometry/voxel_hash_map.hpp"
#include "mapping/pipeline/kitti_drift.hpp"

namespace topomap::mapping {
namespace {

TEST(VoxelHashMap, KeepsAtMostTheGivenPointsPerVoxel) {
  VoxelHashMap map(1.0, 20);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 0.999);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 10000; ++i) points.emplace_back(u(rng), u(rng), u(rng));  // one voxel
  map.add(points);
  map.add(points);
  EXPECT_EQ(map.voxels(), 1u);
  EXPECT_EQ(map.points(), 20u);
  EXPECT_EQ(map.all_points().size(), 20u);
}

TEST(VoxelHashMap, CropDropsVoxelsFarFromTheSensor) {
  VoxelHashMap map(1.0, 20);
  std::vector<Eigen::Vector3d> points;
  for (int x = -200; x <= 200; ++x) points.emplace_back(x + 0.5, 0.5, 0.5);
  map.add(points);
  ASSERT_EQ(map.points(), 401u);
  map.crop(Eigen::Vector3d(100, 0, 0), 50.0);
  EXPECT_EQ(map.points(), 100u);  // x + 0.5 in (50, 150]: 50.5 .. 149.5
  for (const auto& p : map.all_points()) EXPECT_LE((p - Eigen::Vector3d(100, 0, 0)).norm(), 50.0);
}

TEST(VoxelHashMap, NearestAgreesWithBruteForceWithinTheSearchDistance) {
  VoxelHashMap map(0.5, 20);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 3000; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  map.add(points);
  const std::vector<Eigen::Vector3d> kept = map.all_points();
  for (int q = 0; q < 500; ++q) {
    const Eigen::Vector3d query(u(rng), u(rng), u(rng));
    double best = 1e300;
    for (const auto& p : kept) best = std::min(best, (p - query).squaredNorm());
    const double max_d2 = 0.5 * 0.5;  // within one voxel edge: the 27 voxels hold every candidate
    const VoxelHashMap::Neighbour n = map.nearest(query, max_d2);
    if (best < max_d2) {
      ASSERT_GE(n.squared_distance, 0.0);
      EXPECT_DOUBLE_EQ(n.squared_distance, best);
    } else {
      EXPECT_LT(n.squared_distance, 0.0);
    }
  }
}

TEST(VoxelHashMap, TheSearchIsBoundedToTheTwentySevenVoxelsWhateverTheDistanceAsked) {
  VoxelHashMap map(1.0, 20);
  map.add({{2.5, 0.5, 0.5}});  // two voxels along x from the query's voxel (0, 0, 0)
  const Eigen::Vector3d query(0.5, 0.5, 0.5);
  // 2 m away: outside the 27 voxels, so not found even when 10 m is allowed (KISS-ICP's 1-ring search).
  EXPECT_LT(map.nearest(query, 100.0).squared_distance, 0.0);
  EXPECT_LT(map.nearest(query).squared_distance, 0.0);
  // In a neighbour voxel, 1.4 m away: found when the distance allows it, not otherwise.
  map.add({{1.9, 0.5, 0.5}});
  EXPECT_NEAR(map.nearest(query, 100.0).squared_distance, 1.96, 1e-12);
  EXPECT_LT(map.nearest(query, 1.9).squared_distance, 0.0);
}

TEST(VoxelHashMap, AFlatVoxelHasItsNormalAndARingLineHasNoShape) {
  VoxelHashMap map(1.0, 20);
  map.add({{0.1, 0.1, 0.2}, {0.6, 0.1, 0.2}, {0.1, 0.6, 0.2}, {0.6, 0.6, 0.2}, {0.4, 0.3, 0.2}});
  const Eigen::Vector3d n = map.voxel_normal(Eigen::Vector3i(0, 0, 0));
  EXPECT_NEAR(std::abs(n.z()), 1.0, 1e-9);
  map.add({{3.1, 0.5, 0.2}, {3.3, 0.52, 0.2}, {3.5, 0.54, 0.2}, {3.7, 0.56, 0.2}});  // a line
  EXPECT_TRUE(map.voxel_normal(Eigen::Vector3i(3, 0, 0)).isZero());
  EXPECT_FALSE(map.nearest(Eigen::Vector3d(3.4, 0.5, 0.2)).shaped);
  EXPECT_TRUE(map.nearest(Eigen::Vector3d(0.3, 0.3, 0.2)).shaped);
}

TEST(VoxelHashMap, WithItsScanAVoxelIsPlanarOnlyWhenEnoughPointsWereMeasuredInIt) {
  // Five flat kept points, each standing for `n` measured points of the scan they were downsampled from.
  const std::vector<Eigen::Vector3d> kept = {
      {0.1, 0.1, 0.2}, {0.6, 0.1, 0.2}, {0.1, 0.6, 0.2}, {0.6, 0.6, 0.2}, {0.4, 0.3, 0.2}};
  const auto standing_for = [&](std::size_t n) { return std::vector<std::size_t>(kept.size(), n); };
  VoxelHashMap few(1.0, 20);
  few.add(kept, standing_for(1));
  EXPECT_TRUE(few.voxel_normal(Eigen::Vector3i(0, 0, 0)).isZero());  // 5 measured: could be chance
  EXPECT_TRUE(few.nearest(Eigen::Vector3d(0.3, 0.3, 0.2)).shaped);
  VoxelHashMap enough(1.0, 20);
  enough.add(kept, standing_for(VoxelHashMap::kMinPlaneMeasurements / kept.size() + 1));
  EXPECT_NEAR(std::abs(enough.voxel_normal(Eigen::Vector3i(0, 0, 0)).z()), 1.0, 1e-9);
  // Measured points counted over later scans make the voxel planar too, though it keeps no new point.
  VoxelHashMap later(1.0, 5);
  for (int scan = 0; scan < 3 && later.voxel_normal(Eigen::Vector3i(0, 0, 0)).isZero(); ++scan)
    later.add(kept, standing_for(1));
  EXPECT_EQ(later.points(), 5u);
  EXPECT_NEAR(std::abs(later.voxel_normal(Eigen::Vector3i(0, 0, 0)).z()), 1.0, 1e-9);
  EXPECT_THROW(later.add(kept, std::vector<std::size_t>(2, 1)), std::invalid_argument);  // a count a point
}

// A diverged registration asks for points 1e11 m away (or NaN): no neighbour, and no integer overflow
// (the sanitizer tree checks the conversions).
TEST(VoxelHashMap, QueriesFarOutsideAnyMapFindNothing) {
  VoxelHashMap map(1.0, 20);
  map.add({Eigen::Vector3d(0.2, 0.3, 0.4), Eigen::Vector3d(1.1e9, 0.0, 0.0)});
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(2.6e11, -3e11, 1e12), Eigen::Vector3d(-1e300, 0.0, 0.0),
                                   Eigen::Vector3d(std::nan(""), 0.0, 0.0)})
    EXPECT_LT(map.nearest(q).squared_distance, 0.0) << q.transpose();
  EXPECT_EQ(map.voxel_of(Eigen::Vector3d(2.6e11, 0.0, 0.0)).x(),
            map.voxel_of(Eigen::Vector3d(1e300, 0, 0)).x());
  EXPECT_GE(map.nearest(Eigen::Vector3d(0.5, 0.5, 0.5)).squared_distance, 0.0);
}

TEST(VoxelHashMap, RefusesAZeroVoxel) {
  EXPECT_THROW(VoxelHashMap(0.0, 20), std::invalid_argument);
  EXPECT_THROW(VoxelHashMap(1.0, 0), std::invalid_argument);
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(AdaptiveThreshold, StartsAtTheInitialValueAndIgnoresTinyDeviations) {
  AdaptiveThreshold threshold(2.0, 0.1, 100.0);
  EXPECT_DOUBLE_EQ(threshold.threshold(), 2.0);
  for (int i = 0; i < 50; ++i) threshold.update(translation(0.05, 0, 0));
  EXPECT_DOUBLE_EQ(threshold.threshold(), 2.0);
  EXPECT_EQ(threshold.samples(), 0u);
  // A rotation's displacement is measured at the maximum range: 0.1 deg at 100 m is 0.1745 m.
  const Eigen::Isometry3d turn(Eigen::AngleAxisd(0.1 * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(threshold.displacement(turn), 2.0 * 100.0 * std::sin(0.05 * M_PI / 180.0), 1e-12);
}

TEST(AdaptiveThreshold, FollowsInjectedNoiseUpAndDown) {
  AdaptiveThreshold threshold(2.0, 0.1, 100.0);
  std::mt19937 rng(3);
  const auto inject = [&](double sigma, int n) {
    std::normal_distribution<double> noise(0.0, sigma);
    for (int i = 0; i < n; ++i) threshold.update(translation(noise(rng), noise(rng), noise(rng)));
  };
  // The RMS length of a 3D Gaussian deviation is sigma * sqrt(3).
  inject(0.5, 400);
  EXPECT_NEAR(threshold.threshold(), 0.5 * std::sqrt(3.0), 0.15 * 0.5 * std::sqrt(3.0));
  inject(0.2, 600);  // quieter: the threshold comes down within a few windows
  EXPECT_NEAR(threshold.threshold(), 0.2 * std::sqrt(3.0), 0.15 * 0.2 * std::sqrt(3.0));
  inject(1.0, 600);
  EXPECT_NEAR(threshold.threshold(), 1.0 * std::sqrt(3.0), 0.15 * 1.0 * std::sqrt(3.0));
}

io::Poses straight_line(std::size_t frames, double step, double yaw_per_m = 0.0, double scale = 1.0) {
  io::Poses poses;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < frames; ++i) {
    poses.push_back(T);
    Eigen::Isometry3d move = translation(step * scale, 0, 0);
    move.rotate(Eigen::AngleAxisd(yaw_per_m * step, Eigen::Vector3d::UnitZ()));
    T = T * move;
  }
  return poses;
}

TEST(KittiDrift, AScaleErrorOfOnePercentIsOnePercent) {
  const io::Poses truth = straight_line(1200, 1.0);
  const KittiDrift d = kitti_drift(truth, straight_line(1200, 1.0, 0.0, 1.01));
  EXPECT_GT(d.segments, 0u);
  // As in the devkit, a segment ends at the first frame past its nominal length (here up to 1 m more)
  // but its error is divided by the nominal length: up to 1 % more than the scale error.
  constexpr double kPastTheEnd = 0.01;  // relative
  EXPECT_GE(d.translation_percent, 1.0 - 1e-9);
  EXPECT_LE(d.translation_percent, 1.0 * (1.0 + kPastTheEnd));
  EXPECT_NEAR(d.rotation_deg_per_m, 0.0, 1e-9);
  const KittiDrift exact = kitti_drift(truth, truth);
  EXPECT_NEAR(exact.translation_percent, 0.0, 1e-9);
}

TEST(KittiDrift, AHeadingBiasIsItsRatePerMetre) {
  const double bias = 1e-4;  // rad per metre
  const KittiDrift d = kitti_drift(straight_line(1200, 1.0), straight_line(1200, 1.0, bias));
  const double expected = bias * 180.0 / M_PI;  // deg/m; up to 1 % more, as above
  EXPECT_GE(d.rotation_deg_per_m, expected * (1.0 - 1e-9));
  EXPECT_LE(d.rotation_deg_per_m, expected * 1.01);
  EXPECT_GT(d.translation_percent, 0.0);
}

TEST(KittiDrift, ShortPathsHaveNoSegmentAndLengthsMustAgree) {
  EXPECT_EQ(kitti_drift(straight_line(50, 1.0), straight_line(50, 1.0)).segments, 0u);
  EXPECT_THROW(kitti_drift(straight_line(50, 1.0), straight_line(49, 1.0)), std::invalid_argument);
}

TEST(OdometryConfig, KeysAreRangeChecked) {
  MappingConfig c;
  EXPECT_EQ(c.odometry, OdometryMethod::icp);
  EXPECT_NO_THROW(c.validate());
  c.odometry = static_cast<OdometryMethod>(7);  // no such method (a name not allowed: test_config.cpp)
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = MappingConfig();
  c.odometry_max_speed = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = MappingConfig();
  c.odometry_max_consecutive_failures = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = MappingConfig();
  c.odometry_icp_voxel_size = std::nan("");
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = MappingConfig();
  c.odometry_max_points_per_voxel = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = MappingConfig();
  c.odometry = OdometryMethod::gicp;
  EXPECT_NE(to_yaml(c).find("odometry: gicp"), std::string::npos);
}

}  // namespace
}  // namespace topomap::mapping
