// The given odometry's scale calibration (mapping/pipeline/odometry_scale.hpp): a link between two
// simulated keyframe scans measures the scale of an odometry that is long by a known fraction; a corridor
// (no surface facing the motion) and a short step are not used; the link's turn measures a yaw drift per
// metre; the estimates over a drive are the medians of the links, kept at 1 and 0 unless they differ beyond
// the links' noise; the keyframe manager solves its graph with them, and leaves a metric odometry and the
// lidar's own alone.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mapping/odometry/voxel_filter.hpp"
#include "mapping/pipeline/keyframe_manager.hpp"
#include "mapping/pipeline/odometry_scale.hpp"
#include "tests/mapping/odometry_scenes.hpp"

namespace topomap::mapping {
namespace {

// A VLP-16 keyframe step of 8-10 m in the simulated street is registered to within 2 cm along the motion:
// the ratio within 0.3 % of the truth; and its turn to within 0.05 deg: 1e-4 rad a metre.
constexpr double kRatioTolerance = 0.003;
constexpr double kYawTolerance = 1e-4;  // rad/m
// An odometry whose every metre turns 1 mrad too far left (unequal wheel radii): 0.5 deg over a step.
constexpr double kYawDrift = 1e-3;  // rad/m

/// The pose of street_drive()[k] relative to the drive's start (the scenes' frame).
Eigen::Isometry3d drive_pose(std::size_t k) {
  return test::street_drive()[0].inverse() * test::street_drive()[k];
}

/// A keyframe's cloud as the keyframe manager keeps it (0.3 m voxels), of the street scan at drive pose k.
std::vector<Eigen::Vector3d> keyframe_cloud(const simulate::Bvh& scene, std::size_t k) {
  return voxel_downsample(test::scan_of(scene, drive_pose(k), "vlp16", k + 1), 0.3);
}

ScaleLink link_of(double ratio, double weight, bool used = true) {
  ScaleLink l;
  l.used = used;
  l.ratio = ratio;
  l.weight = weight;
  return l;
}

TEST(OdometryScale, IsTheWeightedMedianOfTheUsedLinksOnceThereAreEnough) {
  OdometryScale scale(3);
  scale.add(link_of(1.010, 100.0));
  scale.add(link_of(1.300, 1000.0, false));  // not used: no effect
  scale.add(link_of(1.012, 30.0));
  EXPECT_EQ(scale.scale(), 1.0);  // two links: too few
  scale.add(link_of(1.014, 40.0));
  EXPECT_EQ(scale.links_used(), 3u);
  // Weights 100 (1.010), 30 (1.012), 40 (1.014): half of 170 is reached at 1.010.
  EXPECT_EQ(scale.scale(), 1.010);
  scale.add(link_of(1.013, 200.0));
  EXPECT_EQ(scale.scale(), 1.013);  // 100 + 30 < 185 <= 100 + 30 + 200 (sorted: 1.010, 1.012, 1.013, 1.014)
}

TEST(OdometryScale, StaysOneUnlessTheLinksShowABiasBeyondTheirNoise) {
  // Links spread by 0.2 % (as on the simulated streets) around a true scale: with 60 of them the median's
  // standard error is about 3e-4, so a median 2e-4 off 1 is noise, and 1.2 % is a bias.
  for (const double truth : {1.0, 1.0002, 1.012}) {
    OdometryScale scale;
    for (int k = 0; k < 60; ++k) scale.add(link_of(truth + 0.002 * std::sin(1.7 * k + 0.3), 1.0 + k % 5));
    SCOPED_TRACE("true scale " + std::to_string(truth));
    EXPECT_GT(scale.standard_error(), 1e-4);
    EXPECT_LT(scale.standard_error(), 6e-4);
    if (truth == 1.012)
      EXPECT_NEAR(scale.scale(), truth, 5e-4);
    else
      EXPECT_EQ(scale.scale(), 1.0);
  }
}

TEST(OdometryScale, ALinkMeasuresTheScaleOfAStreetStep) {
  const simulate::Bvh street = test::street_scene();
  const std::size_t a = 20, b = 30;
  const Eigen::Isometry3d T_true = drive_pose(a).inverse() * drive_pose(b);
  ASSERT_GT(T_true.translation().norm(), 5.0);
  const VoxelHashMap map = scale_link_map(keyframe_cloud(street, a), ScaleLinkOptions());
  for (const double bias : {1.02, 0.97}) {
    for (const double drift : {0.0, kYawDrift}) {
      SCOPED_TRACE("odometry " + std::to_string(bias) + " of the true length, yaw drift " +
                   std::to_string(drift) + " rad/m");
      const ScaleLink link = measure_scale_link(map, keyframe_cloud(street, b),
                                                calibrated_motion(T_true, bias, drift), ScaleLinkOptions());
      ASSERT_TRUE(link.used) << link.why;
      EXPECT_NEAR(link.ratio, 1.0 / bias, kRatioTolerance);
      EXPECT_GT(link.weight, ScaleLinkOptions().min_along_normals);
      ASSERT_TRUE(link.yaw_used);
      EXPECT_NEAR(link.yaw_per_m, -drift, kYawTolerance);
    }
  }
}

TEST(OdometryScale, ACorridorOrAShortStepSaysNothingOfTheScale) {
  const simulate::Bvh corridor = test::corridor_scene();
  const auto cloud = [&](double x) {
    return voxel_downsample(test::scan_of(corridor, test::pose(x, 0, 0), "vlp16", 1, false), 0.3);
  };
  const VoxelHashMap map = scale_link_map(cloud(0.0), ScaleLinkOptions());
  const ScaleLink along = measure_scale_link(map, cloud(8.0), test::pose(8.16, 0, 0), ScaleLinkOptions());
  EXPECT_FALSE(along.used);
  EXPECT_NE(along.why.find("surfaces facing the motion"), std::string::npos) << along.why;

  const ScaleLink short_step = measure_scale_link(map, cloud(1.0), test::pose(1.0, 0, 0), ScaleLinkOptions());
  EXPECT_FALSE(short_step.used);
  EXPECT_NE(short_step.why.find("shorter than"), std::string::npos) << short_step.why;
}

TEST(OdometryScale, TheCalibrationOverADriveFindsTheBiasAndFollowsItsSchedule) {
  const simulate::Bvh street = test::street_scene();
  constexpr double kBias = 1.015;  // the odometry is 1.5 % long, and turns kYawDrift too far
  ScaleLinkOptions options;
  options.dense_links = 4;
  options.link_every = 2;
  ScaleCalibration calibration(options, 3);
  std::size_t used = 0;
  constexpr std::size_t kStep = 9, kKeyframes = 12;
  for (std::size_t i = 0; i < kKeyframes; ++i) {
    const std::size_t k = i * kStep;
    const Eigen::Isometry3d T_odometry =
        calibrated_motion(drive_pose(k - (i > 0 ? kStep : 0)).inverse() * drive_pose(k), kBias, kYawDrift);
    const ScaleLink link = calibration.add_keyframe(keyframe_cloud(street, k), i > 0 ? &T_odometry : nullptr);
    if (link.used) ++used;
  }
  EXPECT_EQ(calibration.links_used(), used);
  ASSERT_GE(used, 4u);
  // The links into keyframes 1-4 are measured while fewer than 4 were used; after that only the links out
  // of every second keyframe (5, 7, 9): with every link used, those into keyframes 1, 2, 3, 4, 6, 8, 10.
  ASSERT_EQ(calibration.links_used(), calibration.links_measured());
  EXPECT_EQ(calibration.links_measured(), 7u);
  EXPECT_NEAR(calibration.scale(), 1.0 / kBias, kRatioTolerance);
  EXPECT_NEAR(calibration.yaw_per_m(), -kYawDrift, kYawTolerance);
}

TEST(OdometryScale, TheKeyframeManagerCalibratesABiasedGivenOdometryOnly) {
  const simulate::Bvh street = test::street_scene();
  struct Case {
    double bias;  // odometry length over the true one
    bool from_lidar;
  };
  for (const Case c : {Case{0.98, false}, Case{0.98, true}, Case{1.0, false}}) {
    const double kBias = c.bias;
    const bool from_lidar = c.from_lidar;
    SCOPED_TRACE(std::string(from_lidar ? "lidar" : "given") + " odometry, length " + std::to_string(kBias));
    MappingConfig config;
    config.loop_closure = false;
    KeyframeManager manager(config);
    Eigen::Isometry3d T_odom = Eigen::Isometry3d::Identity();
    for (std::size_t k = 0; k < test::street_drive().size(); k += 2) {
      const double drift = kBias == 1.0 ? 0.0 : kYawDrift;
      if (k > 0)
        T_odom = T_odom * calibrated_motion(drive_pose(k - 2).inverse() * drive_pose(k), kBias, drift);
      manager.add_frame(k, 0.1 * static_cast<double>(k), test::scan_of(street, drive_pose(k), "vlp16", k + 1),
                        T_odom, from_lidar);
    }
    const MappingStats& stats = manager.stats();
    if (from_lidar) {
      EXPECT_EQ(stats.scale_links, 0u);
      EXPECT_EQ(stats.odometry_scale, 1.0);
      EXPECT_EQ(stats.odometry_yaw_per_m, 0.0);
      continue;
    }
    ASSERT_GE(stats.scale_links_used, 10u) << stats.scale_links << " links measured";
    if (kBias == 1.0) {  // a metric odometry is left as it is: no scale or drift is significant
      EXPECT_EQ(stats.odometry_scale, 1.0);
      EXPECT_EQ(stats.odometry_yaw_per_m, 0.0);
      continue;
    }
    EXPECT_NEAR(stats.odometry_scale, 1.0 / kBias, kRatioTolerance);
    EXPECT_NEAR(stats.odometry_yaw_per_m, -kYawDrift, kYawTolerance);
    // The keyframes made after the calibration dead-reckon at the calibrated scale and drift: the
    // distance from a keyframe two thirds along (10 links were used by then) to the last is the true one
    // to 0.5 %, where the odometry's is 2 % short.
    const auto& keyframes = manager.map().keyframes;
    const Keyframe& middle = keyframes[2 * keyframes.size() / 3];
    const Keyframe& last = keyframes.back();
    const double true_length =
        (drive_pose(last.frame_index).translation() - drive_pose(middle.frame_index).translation()).norm();
    ASSERT_GT(true_length, 20.0);
    const double length =
        (last.T_world_keyframe.translation() - middle.T_world_keyframe.translation()).norm();
    EXPECT_NEAR(length / true_length, 1.0, 0.005);
  }
}

}  // namespace
}  // namespace topomap::mapping
