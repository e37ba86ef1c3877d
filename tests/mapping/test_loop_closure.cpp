// Loop closure on its own: candidate selection (gap, radius widened by drift, nearest first, budget),
// registration recovering a known motion with each back end, and verification accepting a revisit with
// drifted estimates while refusing a different place. Until now only the end-to-end sequence covered these.
#include "mapping/place/loop_closure.hpp"

#include <gtest/gtest.h>

#include "mapping/odometry/registration.hpp"
#include "street_scene.hpp"

namespace topomap::mapping {
namespace {

using namespace testing;  // street scenes: pose, street, seen_from, revisit, rotation_error_deg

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
  options.method = GetParam() == "icp" ? RegistrationMethod::icp : RegistrationMethod::gicp;
  options.voxel_size = 0.3;
  const RegistrationResult r = register_clouds(source, target, pose(0.7, -0.2, 3.0), options);
  ASSERT_TRUE(r.converged);
  EXPECT_LT((r.T_target_source.translation() - T_target_source.translation()).norm(), 0.03);
  EXPECT_LT(rotation_error_deg(r.T_target_source, T_target_source), 0.2);
  EXPECT_LT(r.fitness, 0.05);
}

INSTANTIATE_TEST_SUITE_P(BackEnds, RegisterClouds, ::testing::Values("gicp", "icp"));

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
