// Loop closure on its own: candidate selection (gap, radius widened by drift, nearest first, budget),
// registration recovering a known motion with each back end, and verification accepting a revisit with
// drifted estimates while refusing a different place. Until now only the end-to-end sequence covered these.
#include "mapping/loop_closure.hpp"

#include <gtest/gtest.h>

#include <random>

#include "mapping/registration.hpp"
#include "mapping/voxel_filter.hpp"

namespace topomap::mapping {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Isometry3d pose(double x, double y, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  T.linear() = Eigen::AngleAxisd(yaw_deg * kPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

/// A street-like scene in the world frame (metres): ground at z = -1.7 within 25 m, and `boxes` upright
/// boxes (walls, cars) at random places, sampled on their vertical faces every 0.2 m.
std::vector<Eigen::Vector3d> street(unsigned seed, int boxes = 14) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> place(-20.0, 20.0), size(1.0, 6.0), height(1.0, 4.0);
  std::vector<Eigen::Vector3d> points;
  for (double x = -25; x <= 25; x += 0.5)
    for (double y = -25; y <= 25; y += 0.5)
      if (x * x + y * y < 625) points.emplace_back(x, y, -1.7);
  for (int b = 0; b < boxes; ++b) {
    const double cx = place(rng), cy = place(rng), sx = size(rng), sy = size(rng), h = height(rng);
    if (std::hypot(cx, cy) < 4.0) continue;  // keep the sensor's surroundings open
    for (double z = -1.7; z <= -1.7 + h; z += 0.2) {
      for (double t = -0.5; t <= 0.5; t += 0.2 / std::max(sx, sy)) {
        points.emplace_back(cx + t * sx, cy - 0.5 * sy, z);
        points.emplace_back(cx + t * sx, cy + 0.5 * sy, z);
        points.emplace_back(cx - 0.5 * sx, cy + t * sy, z);
        points.emplace_back(cx + 0.5 * sx, cy + t * sy, z);
      }
    }
  }
  return points;
}

/// `points_world` seen from a sensor at `T_world_sensor`, in the sensor frame, within 30 m.
std::vector<Eigen::Vector3d> seen_from(const std::vector<Eigen::Vector3d>& points_world,
                                       const Eigen::Isometry3d& T_world_sensor) {
  std::vector<Eigen::Vector3d> local;
  const Eigen::Isometry3d T_sensor_world = T_world_sensor.inverse();
  for (const auto& p : points_world) {
    const Eigen::Vector3d q = T_sensor_world * p;
    if (q.head<2>().norm() < 30.0) local.push_back(q);
  }
  return voxel_downsample(local, 0.2);
}

double rotation_error_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / kPi;
}

/// Keyframes on a straight line every 2 m (odometry = estimate), empty clouds.
TopoMap line_of_keyframes(int count) {
  TopoMap map;
  for (int k = 0; k < count; ++k) {
    Keyframe kf;
    kf.id = static_cast<KeyframeId>(k);
    kf.T_world_keyframe = kf.T_world_keyframe_odometry = pose(2.0 * k, 0.0, 0.0);
    map.keyframes.push_back(kf);
  }
  return map;
}

TEST(LoopCandidates, RespectTheGapTheRadiusAndTheBudgetNearestFirst) {
  TopoMap map = line_of_keyframes(60);
  // The current keyframe comes back next to keyframes 10..12 (x = 20..24 m).
  map.keyframes[59].T_world_keyframe = pose(22.5, 1.0, 180.0);
  MappingConfig config;
  config.loop_min_keyframe_gap = 30;
  config.loop_search_radius = 3.0;
  config.loop_drift_fraction = 0.0;
  config.loop_max_candidates = 10;
  const std::vector<KeyframeId> found = loop_candidates(map, 59, config);
  ASSERT_EQ(found, (std::vector<KeyframeId>{11, 12, 10})) << "within 3 m of (22.5, 1), nearest first";
  config.loop_max_candidates = 2;
  EXPECT_EQ(loop_candidates(map, 59, config), (std::vector<KeyframeId>{11, 12}));
  // Keyframes 29..58 are too recent whatever their distance.
  map.keyframes[59].T_world_keyframe = pose(2.0 * 40, 0.0, 0.0);
  config.loop_max_candidates = 10;
  for (KeyframeId k : loop_candidates(map, 59, config)) EXPECT_LE(k + 30, 59u) << k;
}

TEST(LoopCandidates, DriftFractionWidensTheRadiusWithThePathDriven) {
  TopoMap map = line_of_keyframes(60);
  map.keyframes[59].T_world_keyframe = pose(0.0, 10.0, 0.0);  // 10 m beside keyframe 0, 118 m driven
  MappingConfig config;
  config.loop_search_radius = 3.0;
  config.loop_drift_fraction = 0.0;
  EXPECT_TRUE(loop_candidates(map, 59, config).empty());
  config.loop_drift_fraction = 0.1;  // 3 m + 10 % of 118 m reaches keyframe 0
  const std::vector<KeyframeId> found = loop_candidates(map, 59, config);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front(), 0u);
}

class RegisterClouds : public ::testing::TestWithParam<std::string> {};

TEST_P(RegisterClouds, RecoversAKnownMotion) {
  const std::vector<Eigen::Vector3d> scene = street(3);
  const Eigen::Isometry3d T_target_source = pose(1.0, -0.4, 6.0);
  const std::vector<Eigen::Vector3d> target = seen_from(scene, Eigen::Isometry3d::Identity());
  const std::vector<Eigen::Vector3d> source = seen_from(scene, T_target_source);
  RegistrationOptions options;
  options.method = GetParam();
  options.voxel_size = 0.3;
  const RegistrationResult r = register_clouds(source, target, pose(0.7, -0.2, 3.0), options);
  ASSERT_TRUE(r.converged);
  EXPECT_LT((r.T_target_source.translation() - T_target_source.translation()).norm(), 0.03);
  EXPECT_LT(rotation_error_deg(r.T_target_source, T_target_source), 0.2);
  EXPECT_LT(r.fitness, 0.05);
}

INSTANTIATE_TEST_SUITE_P(BackEnds, RegisterClouds, ::testing::Values("gicp", "icp"));

/// Keyframes 0..40 along a loop; keyframe 40 revisits keyframe 0's place. The estimates of keyframe 40
/// are off by `drift` (odometry drift), the clouds are the true views of `scene_0` and `scene_40`.
TopoMap revisit(const std::vector<Eigen::Vector3d>& scene_0, const std::vector<Eigen::Vector3d>& scene_40,
                const Eigen::Isometry3d& T_world_40_true, const Eigen::Isometry3d& drift) {
  TopoMap map;
  for (int k = 0; k <= 40; ++k) {
    Keyframe kf;
    kf.id = static_cast<KeyframeId>(k);
    const double a = 2.0 * kPi * k / 40.0;  // a circle of radius 20 m, 126 m driven
    kf.T_world_keyframe = kf.T_world_keyframe_odometry =
        pose(20.0 * std::sin(a), 20.0 * (1 - std::cos(a)), 0);
    map.keyframes.push_back(kf);
  }
  map.keyframes[0].T_world_keyframe = map.keyframes[0].T_world_keyframe_odometry =
      Eigen::Isometry3d::Identity();
  map.keyframes[0].points_local = seen_from(scene_0, Eigen::Isometry3d::Identity());
  map.keyframes[40].points_local = seen_from(scene_40, T_world_40_true);
  map.keyframes[40].T_world_keyframe = map.keyframes[40].T_world_keyframe_odometry = T_world_40_true * drift;
  return map;
}

TEST(VerifyLoop, AcceptsARevisitWithDriftedEstimatesAndMeasuresTheTruePose) {
  const std::vector<Eigen::Vector3d> scene = street(5);
  const Eigen::Isometry3d T_world_40 = pose(1.5, 0.8, 170.0);  // back the other way
  const TopoMap map = revisit(scene, scene, T_world_40, pose(2.0, -1.5, 3.0));
  MappingConfig config;
  double fitness = -1.0;
  const std::optional<LoopClosure> loop = verify_loop(map, 0, 40, config, &fitness);
  ASSERT_TRUE(loop.has_value()) << "fitness " << fitness;
  EXPECT_LT((loop->T_old_new.translation() - T_world_40.translation()).norm(), 0.05);
  EXPECT_LT(rotation_error_deg(loop->T_old_new, T_world_40), 0.3);
  EXPECT_GE(fitness, 0.0);
}

TEST(VerifyLoop, RefusesADifferentPlace) {
  const TopoMap map = revisit(street(5), street(6), pose(1.5, 0.8, 10.0), pose(1.0, 0.5, 2.0));
  EXPECT_FALSE(verify_loop(map, 0, 40, MappingConfig{}).has_value());
}

}  // namespace
}  // namespace topomap::mapping
