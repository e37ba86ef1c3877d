// The lidar models: beam geometry as specified, ranges to a known plane, and the stated range noise.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/simulate/lidar.hpp"
#include "tools/simulate/patches.hpp"

namespace topomap::simulate {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// A flat ground 1.73 m below the sensor, 400 m x 400 m.
Bvh flat_ground() {
  std::vector<Patch> patches;
  patches.push_back({Eigen::Vector3d(-200, -200, -1.73), Eigen::Vector3d(400, 0, 0),
                     Eigen::Vector3d(0, 400, 0), true, SurfaceLabel::ground});
  return Bvh(triangulate(patches));
}

TEST(LidarModel, Vlp16AndHdl64HaveTheirBeamsAndResolution) {
  const LidarModel vlp = LidarModel::vlp16();
  ASSERT_EQ(vlp.elevations.size(), 16u);
  EXPECT_NEAR(vlp.elevations.front(), -15 * kDeg, 1e-12);
  EXPECT_NEAR(vlp.elevations.back(), 15 * kDeg, 1e-12);
  EXPECT_EQ(vlp.columns, 1800);  // 0.2 deg
  EXPECT_EQ(vlp.max_range, 100.0);
  const LidarModel hdl = LidarModel::hdl64();
  ASSERT_EQ(hdl.elevations.size(), 64u);
  EXPECT_NEAR(hdl.elevations.front(), 2 * kDeg, 1e-12);
  EXPECT_NEAR(hdl.elevations.back(), -24.33 * kDeg, 1e-12);
  EXPECT_EQ(LidarModel::by_name("hdl64").name, "hdl64");
  EXPECT_THROW(LidarModel::by_name("os1"), std::invalid_argument);
  const auto directions = vlp.ray_directions();
  ASSERT_EQ(directions.size(), vlp.rays_per_scan());
  for (const auto& d : directions) ASSERT_NEAR(d.norm(), 1.0, 1e-12);
}

TEST(CastScan, DownwardBeamsHitAFlatGroundAtTheirRangeWithTheStatedNoise) {
  const Bvh ground = flat_ground();
  const LidarModel vlp = LidarModel::vlp16();
  Rng rng(11);
  const io::PointCloud scan =
      cast_scan(ground, vlp, vlp.ray_directions(), Eigen::Isometry3d::Identity(), rng);
  // 7 of the 16 beams point down (-15 ... -3 deg); the -1 deg beam meets the ground at 99 m, inside 100 m.
  ASSERT_EQ(scan.points.size(), 8u * 1800u);
  double sum = 0.0, sum2 = 0.0;
  for (const Eigen::Vector3d& p : scan.points) {
    const double elevation = std::asin(p.normalized().z());
    const double expected_range = 1.73 / std::sin(-elevation);
    const double error = p.norm() - expected_range;
    sum += error;
    sum2 += error * error;
  }
  const double n = static_cast<double>(scan.points.size());
  EXPECT_NEAR(sum / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / n), vlp.range_noise, 0.1 * vlp.range_noise);
}

TEST(CastScan, ATiltedSensorSeesTheGroundTiltedInItsOwnFrame) {
  const Bvh ground = flat_ground();
  LidarModel vlp = LidarModel::vlp16();
  vlp.range_noise = 0.0;
  Rng rng(1);
  Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();
  T_world_lidar.linear() =
      Eigen::AngleAxisd(5 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();  // nose down
  const io::PointCloud scan = cast_scan(ground, vlp, vlp.ray_directions(), T_world_lidar, rng);
  ASSERT_GT(scan.points.size(), 1000u);
  for (const Eigen::Vector3d& p : scan.points) ASSERT_NEAR((T_world_lidar * p).z(), -1.73, 1e-9);
}

TEST(CastScan, IntensityIsReflectanceTimesCosineOfIncidence) {
  const Bvh ground = flat_ground();
  LidarModel vlp = LidarModel::vlp16();
  vlp.range_noise = 0.0;
  Rng rng(1);
  const io::PointCloud scan =
      cast_scan(ground, vlp, vlp.ray_directions(), Eigen::Isometry3d::Identity(), rng);
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const double cos_incidence = std::abs(scan.points[i].normalized().z());
    ASSERT_NEAR(scan.intensity[i], reflectance(SurfaceLabel::ground) * cos_incidence, 1e-6);
  }
}

}  // namespace
}  // namespace topomap::simulate
