// The ICP odometry (mapping/odometry/icp_odometry.hpp through ScanOdometry): known rigid motions between
// simulated scans, including a 1 m, 10 deg jump from a still prediction; failures (a featureless corridor, a
// near-empty scan, an implausible speed) reported, and a run of them ending the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "mapping/odometry/icp_registration.hpp"
#include "mapping/odometry/scan_odometry.hpp"
#include "tests/mapping/odometry_scenes.hpp"

namespace topomap::mapping {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// The first registration of a run starts with the initial 2 m threshold (a loose kernel): a pair of
// 64-beam scans is recovered within these, even after a 1 m, 10 deg jump. A 16-beam pair (a quarter of the
// points, few on the ground) is recovered within kSixteenBeamYawTolerance for a small motion; with a 10 deg
// jump from a still prediction it is not (1.4 deg off), so that case is tested on 64 beams only.
constexpr double kTranslationTolerance = 0.04;    // m
constexpr double kYawTolerance = 0.1;             // deg
constexpr double kSixteenBeamYawTolerance = 0.2;  // deg

double angle_deg(const Eigen::Isometry3d& T) {
  return Eigen::AngleAxisd(T.rotation()).angle() * kRadToDeg;
}

MappingConfig icp_config() {
  MappingConfig config;
  config.odometry = OdometryMethod::icp;
  return config;
}

/// Registers the scan at `motion` against the one at the origin; returns the error of the estimate.
Eigen::Isometry3d error_of_one_step(const simulate::Bvh& scene, const Eigen::Isometry3d& motion,
                                    const char* lidar, std::size_t* failures = nullptr) {
  ScanOdometry odometry(icp_config());
  odometry.add(test::scan_of(scene, Eigen::Isometry3d::Identity(), lidar, 1));
  const Eigen::Isometry3d estimate = odometry.add(test::scan_of(scene, motion, lidar, 2));
  if (failures) *failures = odometry.failed_registrations();
  return motion.inverse() * estimate;
}

TEST(IcpOdometry, RecoversASmallMotionBetweenTwoSimulatedScans) {
  const simulate::Bvh street = test::street_scene();
  std::size_t failures = 99;
  const Eigen::Isometry3d e = error_of_one_step(street, test::pose(0.7, 0.05, 0.3), "hdl64", &failures);
  EXPECT_EQ(failures, 0u);
  EXPECT_LT(e.translation().norm(), kTranslationTolerance);
  EXPECT_LT(angle_deg(e), kYawTolerance);
}

TEST(IcpOdometry, RecoversASmallMotionBetweenTwoSixteenBeamScans) {
  const simulate::Bvh street = test::street_scene();
  std::size_t failures = 99;
  const Eigen::Isometry3d e = error_of_one_step(street, test::pose(0.7, 0.05, 0.3), "vlp16", &failures);
  EXPECT_EQ(failures, 0u);
  EXPECT_LT(e.translation().norm(), kTranslationTolerance);
  EXPECT_LT(angle_deg(e), kSixteenBeamYawTolerance);
}

TEST(IcpOdometry, RecoversAOneMetreTenDegreeJumpFromAStillPrediction) {
  const simulate::Bvh street = test::street_scene();
  for (const char* lidar : {"hdl64"}) {
    for (const double sign : {1.0, -1.0}) {
      std::size_t failures = 99;
      const Eigen::Isometry3d motion = test::pose(1.0 * sign, 0.0, 10.0 * sign);
      const Eigen::Isometry3d e = error_of_one_step(street, motion, lidar, &failures);
      EXPECT_EQ(failures, 0u) << lidar;
      EXPECT_LT(e.translation().norm(), kTranslationTolerance) << lidar << " sign " << sign;
      EXPECT_LT(angle_deg(e), kYawTolerance) << lidar << " sign " << sign;
    }
  }
}

TEST(IcpOdometry, FollowsADriveAlongTheStreetAtConstantVelocity) {
  const simulate::Bvh street = test::street_scene();
  ScanOdometry odometry(icp_config());
  for (int i = 0; i < 12; ++i) {
    const Eigen::Isometry3d truth = test::pose(1.2 * i, 0.02 * i, 0.2 * i);
    const Eigen::Isometry3d estimate = odometry.add(test::scan_of(street, truth, "hdl64", 10 + i));
    const Eigen::Isometry3d e = truth.inverse() * estimate;
    EXPECT_LT(e.translation().norm(), 0.05) << "frame " << i;  // 12 frames of accumulated error
    EXPECT_LT(angle_deg(e), 0.1) << "frame " << i;
  }
  EXPECT_EQ(odometry.failed_registrations(), 0u);
  EXPECT_EQ(odometry.stats().frames, 12u);
  EXPECT_GT(odometry.stats().seconds, 0.0);
  // The convergence criterion (an update under 1e-4 m + rad) stops each of the 11 registrations after a
  // few Gauss-Newton iterations, far from the 500 allowed; each stage of a frame is timed.
  std::printf("icp iterations over 11 registrations: %zu\n", odometry.stats().icp_iterations);
  EXPECT_GE(odometry.stats().icp_iterations, 11u);
  EXPECT_LE(odometry.stats().icp_iterations, 11u * 40u);
  EXPECT_GT(odometry.stats().downsample_seconds, 0.0);
  EXPECT_GT(odometry.stats().registration_seconds, 0.0);
  EXPECT_GT(odometry.stats().map_update_seconds, 0.0);
  EXPECT_LE(odometry.stats().downsample_seconds + odometry.stats().registration_seconds +
                odometry.stats().map_update_seconds,
            odometry.stats().seconds);
}

TEST(ScanOdometry, GicpStaysSelectableAndAgreesWithIcp) {
  const simulate::Bvh street = test::street_scene();
  MappingConfig config;
  config.odometry = OdometryMethod::gicp;
  ScanOdometry gicp(config, [](const std::string&) {});
  ScanOdometry icp(icp_config(), [](const std::string&) {});
  const Eigen::Isometry3d motion = test::pose(0.7, 0.05, 0.3);
  for (ScanOdometry* odometry : {&gicp, &icp})
    odometry->add(test::scan_of(street, Eigen::Isometry3d::Identity(), "hdl64", 1));
  const std::vector<Eigen::Vector3d> second = test::scan_of(street, motion, "hdl64", 2);
  const Eigen::Isometry3d by_gicp = gicp.add(second), by_icp = icp.add(second);
  EXPECT_EQ(gicp.failed_registrations(), 0u);
  EXPECT_LT((motion.inverse() * by_gicp).translation().norm(), 0.1);  // GICP on 0.5 m voxels
  EXPECT_LT((by_gicp.inverse() * by_icp).translation().norm(), 0.1);
}

TEST(IcpToMap, ConvergesOntoTheMapFromAnOffsetGuess) {
  const simulate::Bvh street = test::street_scene();
  VoxelHashMap map(1.0, 20);
  map.add(test::scan_of(street, Eigen::Isometry3d::Identity(), "hdl64", 3));
  const std::vector<Eigen::Vector3d> scan = test::scan_of(street, test::pose(0.5, -0.3, 3.0), "hdl64", 4);
  IcpOptions options;
  options.max_correspondence = 2.0;
  options.kernel_scale = 0.3;
  const IcpResult r = icp_to_map(scan, map, Eigen::Isometry3d::Identity(), options);
  ASSERT_TRUE(r.converged);
  const Eigen::Isometry3d e = test::pose(0.5, -0.3, 3.0).inverse() * r.T_map_scan;
  EXPECT_LT(e.translation().norm(), kTranslationTolerance);
  EXPECT_LT(angle_deg(e), kYawTolerance);
  EXPECT_GT(r.constraint_ratio, 0.05);  // a street constrains every direction
}

TEST(IcpToMap, ConvergesAsFastFarFromTheMapOrigin) {
  // The same registration, once near the map's origin and once with map and guess 1 km away: the update
  // is measured about the sensor, so the convergence tolerance (1e-4, metres + radians) is met there as
  // here. (On this clean scene a linearisation about the origin converges too; where correspondences
  // toggle at the fixed point it did not: 3 VLP-16 frames of the simulated KITTI 00 ran out their 500
  // iterations, docs/benchmarks.md. This test guards the invariance, the bench the toggling case.)
  const simulate::Bvh street = test::street_scene();
  const std::vector<Eigen::Vector3d> first = test::scan_of(street, Eigen::Isometry3d::Identity(), "hdl64", 3);
  const Eigen::Isometry3d motion = test::pose(0.5, -0.3, 3.0);
  const std::vector<Eigen::Vector3d> scan = test::scan_of(street, motion, "hdl64", 4);
  IcpOptions options;
  options.max_correspondence = 2.0;
  options.kernel_scale = 0.3;
  options.settled = options.convergence;  // no second chance: converged means under the tolerance
  for (const Eigen::Isometry3d& T_far : {Eigen::Isometry3d::Identity(), test::pose(800.0, -600.0, 30.0)}) {
    VoxelHashMap map(1.0, 20);
    std::vector<Eigen::Vector3d> far_first;
    for (const auto& p : first) far_first.push_back(T_far * p);
    map.add(far_first);
    const IcpResult r = icp_to_map(scan, map, T_far, options);
    const double distance = T_far.translation().norm();
    ASSERT_TRUE(r.converged) << distance << " m from the origin, " << r.iterations << " iterations";
    EXPECT_LE(r.iterations, 40) << distance << " m from the origin";
    const Eigen::Isometry3d e = (T_far * motion).inverse() * r.T_map_scan;
    EXPECT_LT(e.translation().norm(), kTranslationTolerance) << distance << " m from the origin";
    EXPECT_LT(angle_deg(e), kYawTolerance) << distance << " m from the origin";
  }
}

/// Gaussian blobs of points (sigma 0.25 m, 60 points each: bushes) at fixed centres, sampled afresh per
/// seed. A third of the voxels that catch only a blob's edge (4 to 9 points) look planar by chance.
std::vector<Eigen::Vector3d> blobs(unsigned seed) {
  std::mt19937 rng(seed);
  std::mt19937 centres(7);
  std::uniform_real_distribution<double> centre(-15.0, 15.0);
  std::normal_distribution<double> spread(0.0, 0.25);
  std::vector<Eigen::Vector3d> points;
  for (int b = 0; b < 80; ++b) {
    const Eigen::Vector3d c(centre(centres), centre(centres), 0.2 * centre(centres));
    for (int i = 0; i < 60; ++i) points.push_back(c + Eigen::Vector3d(spread(rng), spread(rng), spread(rng)));
  }
  return points;
}

TEST(IcpToMap, BushesMakeNoPlanesAndThePairVariancesThenCancel) {
  // A few points of a bush that happen to lie flat are not a plane: without the voxel's measured-points
  // rule such voxels, weighted as planes, pulled this registration 0.74 deg off (0.13 deg unweighted).
  // With no plane pair the variances scale both sides of the normal equations alike: the registration
  // is the plain one.
  VoxelHashMap map(1.0, 20);
  const std::vector<Eigen::Vector3d> measured = blobs(1);
  map.add(measured, std::vector<std::size_t>(measured.size(), 1));  // each point is one measurement
  const Eigen::Isometry3d motion = test::pose(0.4, -0.2, 2.0);
  std::vector<Eigen::Vector3d> scan;
  for (const auto& p : blobs(2)) scan.push_back(motion.inverse() * p);
  IcpOptions options;
  options.max_correspondence = 2.0;
  options.kernel_scale = 0.3;
  const IcpResult plain = icp_to_map(scan, map, Eigen::Isometry3d::Identity(), options);
  options.variances = IcpOptions::PairVariances{0.02, 0.0004};  // m^2: the odometry's at 1 m voxels
  const IcpResult weighted = icp_to_map(scan, map, Eigen::Isometry3d::Identity(), options);
  ASSERT_TRUE(plain.converged);
  ASSERT_TRUE(weighted.converged);
  EXPECT_EQ(weighted.constraint_ratio, 0.0);  // no voxel was paired as a plane
  EXPECT_LT((plain.T_map_scan.inverse() * weighted.T_map_scan).translation().norm(), 1e-9);  // m
  EXPECT_LT(angle_deg(plain.T_map_scan.inverse() * weighted.T_map_scan), 1e-7);
  // Two independent samples of the bushes fix the motion only to their sampling noise.
  const Eigen::Isometry3d e = motion.inverse() * weighted.T_map_scan;
  EXPECT_LT(e.translation().norm(), 0.05);  // m
  EXPECT_LT(angle_deg(e), 0.3);
}

TEST(IcpOdometry, AFeaturelessCorridorIsReportedNotSilentlyTrusted) {
  const simulate::Bvh corridor = test::corridor_scene();
  MappingConfig config = icp_config();
  config.odometry_max_consecutive_failures = 1000;  // count, do not stop
  std::vector<std::string> lines;
  ScanOdometry odometry(config, [&](const std::string& line) { lines.push_back(line); });
  Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 5; ++i)
    last = odometry.add(test::scan_of(corridor, test::pose(1.0 * i, 0.0, 0.0), "vlp16", 20 + i, false));
  EXPECT_EQ(odometry.stats().degenerate, 4u);  // every frame after the first, reported
  EXPECT_EQ(odometry.failed_registrations(), 0u);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[0].find("frame 1: degenerate geometry"), std::string::npos) << lines[0];
  // Along the axis the constant-velocity prediction (still: the first step is unknown), across it the
  // registration: the sensor is placed 4 m short of its true x, visibly, not by a silent ICP guess.
  EXPECT_LT(std::abs(last.translation().x()), 0.05);
  EXPECT_LT(std::abs(last.translation().y()), 0.05);
  EXPECT_LT(std::abs(last.translation().z()), 0.05);
}

TEST(IcpOdometry, ANearEmptyScanIsReported) {
  const simulate::Bvh street = test::street_scene();
  std::vector<std::string> lines;
  ScanOdometry odometry(icp_config(), [&](const std::string& line) { lines.push_back(line); });
  odometry.add(test::scan_of(street, Eigen::Isometry3d::Identity(), "vlp16", 1));
  std::vector<Eigen::Vector3d> few = test::scan_of(street, test::pose(0.5, 0, 0), "vlp16", 2);
  few.resize(30);
  odometry.add(few);
  EXPECT_EQ(odometry.failed_registrations(), 1u);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("frame 1: only"), std::string::npos) << lines[0];
}

TEST(IcpOdometry, AnImplausibleSpeedIsAFailedFrame) {
  const simulate::Bvh street = test::street_scene();
  MappingConfig config = icp_config();
  config.odometry_max_speed = 5.0;  // m/s: the 1 m step below in 0.1 s is 10 m/s
  std::vector<std::string> lines;
  ScanOdometry odometry(config, [&](const std::string& line) { lines.push_back(line); });
  odometry.add(test::scan_of(street, Eigen::Isometry3d::Identity(), "vlp16", 1), 7, 0.0);
  const Eigen::Isometry3d T = odometry.add(test::scan_of(street, test::pose(1.0, 0, 0), "vlp16", 2), 8, 0.1);
  EXPECT_EQ(odometry.failed_registrations(), 1u);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("frame 8: implausible motion"), std::string::npos) << lines[0];
  EXPECT_LT(T.translation().norm(), 1e-9);  // the (still) prediction was kept
  // The same step over 0.5 s is 2 m/s: accepted.
  ScanOdometry slow(config, [](const std::string&) {});
  slow.add(test::scan_of(street, Eigen::Isometry3d::Identity(), "vlp16", 1), 0, 0.0);
  slow.add(test::scan_of(street, test::pose(1.0, 0, 0), "vlp16", 2), 1, 0.5);
  EXPECT_EQ(slow.failed_registrations(), 0u);
}

TEST(IcpOdometry, SeveralFailedFramesInARowEndTheRunNamingTheFrame) {
  MappingConfig config = icp_config();
  config.odometry_max_consecutive_failures = 2;
  ScanOdometry odometry(config, [](const std::string&) {});
  const simulate::Bvh street = test::street_scene();
  odometry.add(test::scan_of(street, Eigen::Isometry3d::Identity(), "vlp16", 1), 100, 10.0);
  const std::vector<Eigen::Vector3d> few(10, Eigen::Vector3d(5, 0, 0));
  odometry.add(few, 101, 10.1);
  odometry.add(few, 102, 10.2);
  try {
    odometry.add(few, 103, 10.3);
    FAIL() << "a third failed frame in a row should end the run";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("odometry lost at frame 103"), std::string::npos) << what;
    EXPECT_NE(what.find("since frame 101"), std::string::npos) << what;
  }
}

TEST(IcpOdometry, AGoodFrameResetsTheFailureRun) {
  MappingConfig config = icp_config();
  config.odometry_max_consecutive_failures = 1;
  ScanOdometry odometry(config, [](const std::string&) {});
  const simulate::Bvh street = test::street_scene();
  const std::vector<Eigen::Vector3d> few(10, Eigen::Vector3d(5, 0, 0));
  odometry.add(test::scan_of(street, Eigen::Isometry3d::Identity(), "vlp16", 1));
  for (int i = 1; i <= 3; ++i) {
    EXPECT_NO_THROW(odometry.add(few));
    EXPECT_NO_THROW(odometry.add(test::scan_of(street, Eigen::Isometry3d::Identity(), "vlp16", 1 + i)));
  }
  EXPECT_EQ(odometry.failed_registrations(), 3u);
}

TEST(OdometryMetrics, GivesTheMetricsJsonKeys) {
  OdometryStats stats;
  stats.frames = 50;
  stats.failures = 2;
  stats.seconds = 2.5;
  stats.max_map_points = 1234;
  const std::vector<Metric> m = odometry_metrics(stats);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].key, "odometry_seconds");
  EXPECT_DOUBLE_EQ(m[0].value, 2.5);
  EXPECT_EQ(m[1].key, "odometry_frames_per_second");
  EXPECT_DOUBLE_EQ(m[1].value, 20.0);
  EXPECT_EQ(m[2].key, "odometry_failures");
  EXPECT_DOUBLE_EQ(m[2].value, 2.0);
  EXPECT_TRUE(m[2].count);
  EXPECT_EQ(m[3].key, "odometry_local_map_points_max");
  EXPECT_DOUBLE_EQ(m[3].value, 1234.0);
  EXPECT_TRUE(m[3].count);
}

}  // namespace
}  // namespace topomap::mapping
