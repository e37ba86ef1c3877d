// polytope/observation.hpp: a cloud that observed nothing around the query is recognised as such.
#include "polytope/observation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/cloud_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::polytope {
namespace {

/// `n` points on a ring of radius r at height z, spanning `degrees` of azimuth from -180.
std::vector<Eigen::Vector3d> ring(int n, double r, double z, double degrees = 360.0) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double a = -M_PI + (degrees * M_PI / 180.0) * (i + 0.5) / n;
    out.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return out;
}

TEST(Observation, EmptyNanAndZeroCloudsObserveNothing) {
  const ObservationRule rule;
  const Eigen::Vector3d q = Eigen::Vector3d::Zero();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector3d> empty, nans(5000, Eigen::Vector3d(nan, 1, 2)), zeros(5000, q);
  for (const auto* cloud : {&empty, &nans, &zeros}) {
    const Observation seen = observe(*cloud, q, rule.near_range_m);
    EXPECT_EQ(seen.points, 0u);
    EXPECT_EQ(seen.azimuth_coverage, 0.0);
    EXPECT_NE(why_unobserved(seen, rule).find("0 points"), std::string::npos) << why_unobserved(seen, rule);
  }
}

TEST(Observation, PointsNearTheQueryDoNotCountAndFarOnesDo) {
  const Observation near = observe(ring(5000, 0.04, 0.0), Eigen::Vector3d::Zero(), 0.05);
  EXPECT_EQ(near.points, 0u);
  const Observation far = observe(ring(5000, 50.0, 0.0), Eigen::Vector3d(1, 2, 0), 0.05);
  EXPECT_EQ(far.points, 5000u);
  EXPECT_DOUBLE_EQ(far.azimuth_coverage, 1.0);
}

TEST(Observation, FullRingIsObservedAndAHalfRingIsNotUnderTheDefaultRule) {
  const ObservationRule rule;
  const Observation full = observe(ring(2000, 5.0, -1.5), Eigen::Vector3d::Zero(), 0.05);
  EXPECT_EQ(full.points, 2000u);
  EXPECT_DOUBLE_EQ(full.azimuth_coverage, 1.0);
  EXPECT_EQ(why_unobserved(full, rule), "");

  const Observation third = observe(ring(2000, 5.0, -1.5, 120.0), Eigen::Vector3d::Zero(), 0.05);
  EXPECT_NEAR(third.azimuth_coverage, 12.0 / kAzimuthSectors, 1e-12);
  const std::string why = why_unobserved(third, rule);
  EXPECT_NE(why.find("12 of 36"), std::string::npos) << why;
  ObservationRule narrow_sensor = rule;
  narrow_sensor.min_azimuth_coverage = 0.3;
  EXPECT_EQ(why_unobserved(third, narrow_sensor), "");
}

TEST(Observation, TooFewPointsIsSaidWithTheCountAndTheMinimum) {
  const Observation seen = observe(ring(999, 5.0, 0.0), Eigen::Vector3d::Zero(), 0.05);
  const std::string why = why_unobserved(seen, ObservationRule{});
  EXPECT_NE(why.find("999 points"), std::string::npos) << why;
  EXPECT_NE(why.find("at least 1000"), std::string::npos) << why;
}

TEST(Observation, RuleOutOfRangeIsRefused) {
  ObservationRule rule;
  rule.min_azimuth_coverage = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(why_unobserved(Observation{}, rule), std::invalid_argument);
  rule.min_azimuth_coverage = 1.5;
  EXPECT_THROW(why_unobserved(Observation{}, rule), std::invalid_argument);
}

TEST(Observation, RealKittiScansAreObservedUnderTheDefaultRule) {
  TOPOMAP_REQUIRE_SHARED(folder, "data/kitti/scans_6frames/velodyne");
  for (int i = 0; i < 6; ++i) {
    const std::string path = folder + "/00000" + std::to_string(i) + ".bin";
    const io::PointCloud cloud = io::read_kitti_bin(path);
    const Observation seen = observe(cloud.points, Eigen::Vector3d::Zero(), 0.05);
    EXPECT_EQ(why_unobserved(seen, ObservationRule{}), "") << path;
    EXPECT_GT(seen.azimuth_coverage, 0.9) << path;
  }
}

}  // namespace
}  // namespace topomap::polytope
