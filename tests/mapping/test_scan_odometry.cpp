// Odometry by registration: a synthetic known motion, and the real KITTI scans' known forward motion.
#include "mapping/odometry/scan_odometry.hpp"

#include <gtest/gtest.h>

#include <random>

#include "io/cloud_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::mapping {
namespace {

/// A street: two building facades with recesses and a few poles, sampled densely (world frame).
std::vector<Eigen::Vector3d> street() {
  std::vector<Eigen::Vector3d> points;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 60000; ++i) {
    const double x = -40.0 + 120.0 * u(rng), z = -1.7 + 6.0 * u(rng);
    const double recess = std::fmod(std::abs(x), 17.0) < 5.0 ? 2.0 : 0.0;  // structure along x
    points.emplace_back(x, 8.0 + recess, z);
    points.emplace_back(x, -7.0 - 0.5 * recess, z);
  }
  // Parked cars (boxes 4 x 2 x 1.5 m): faces across the street constrain the motion along it.
  for (int car = 0; car < 12; ++car) {
    const double cx = -30.0 + 9.0 * car + 3.0 * u(rng), cy = (car % 2 ? 5.0 : -4.5);
    for (int k = 0; k < 1500; ++k) {
      const double a = u(rng), b = u(rng);
      const double z = -1.7 + 1.5 * b;
      points.emplace_back(cx - 2.0 + 4.0 * a, cy - 1.0, z);
      points.emplace_back(cx - 2.0 + 4.0 * a, cy + 1.0, z);
      points.emplace_back(cx - 2.0, cy - 1.0 + 2.0 * a, z);
      points.emplace_back(cx + 2.0, cy - 1.0 + 2.0 * a, z);
    }
  }
  for (double px : {3.0, 14.0, 29.0, 47.0})
    for (double z = -1.7; z < 3.0; z += 0.1)
      points.emplace_back(px, 4.0, z), points.emplace_back(px + 0.2, 4.0, z);
  return points;
}

TEST(ScanOdometry, RecoversASyntheticForwardMotion) {
  const auto world = street();
  MappingConfig config;
  ScanOdometry odometry(config);
  Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 5; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(0.8 * i, 0.05 * i, 0.0);
    T.rotate(Eigen::AngleAxisd(0.004 * i, Eigen::Vector3d::UnitZ()));
    std::vector<Eigen::Vector3d> scan;
    for (const auto& p : world)
      if ((p - T.translation()).norm() < 40.0) scan.push_back(T.inverse() * p);
    last = odometry.add(scan);
    EXPECT_LT((last.translation() - T.translation()).norm(), 0.05) << "frame " << i;
  }
  EXPECT_EQ(odometry.failed_registrations(), 0u);
}

TEST(ScanOdometry, RealKittiScansMoveForward) {
  TOPOMAP_REQUIRE_SHARED(dir, "data/kitti/scans_6frames/velodyne");
  MappingConfig config;
  ScanOdometry odometry(config);
  Eigen::Isometry3d previous = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    const Eigen::Isometry3d T =
        odometry.add(io::read_kitti_bin(dir + "/00000" + std::to_string(i) + ".bin").points);
    if (i == 0) continue;
    const Eigen::Isometry3d step = previous.inverse() * T;
    // The data's README: consecutive frames move about 0.7 m forward and turn about 0.2 degrees.
    EXPECT_NEAR(step.translation().x(), 0.7, 0.1) << "frame " << i;
    EXPECT_LT(std::abs(step.translation().y()), 0.1);
    EXPECT_LT(Eigen::AngleAxisd(step.linear()).angle(), 0.5 * M_PI / 180.0);
    previous = T;
  }
}

}  // namespace
}  // namespace topomap::mapping
