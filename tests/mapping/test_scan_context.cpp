// Place recognition: the Scan Context descriptor is invariant to the sensor's yaw and measures it, a
// revisit in the reverse direction is retrieved and verified with the right pose, the candidate budget is
// honoured, and a revisit whose odometry is 30 m off (out of every position search) is still found from
// the descriptor alone and verified before it counts.
#include "mapping/place/scan_context.hpp"

#include <gtest/gtest.h>

#include "mapping/place/loop_closure.hpp"
#include "mapping/place/ring_key_index.hpp"
#include "street_scene.hpp"

namespace topomap::mapping {
namespace {

using namespace testing;  // street scenes: pose, street, seen_from, revisit, rotation_error_deg

constexpr double kSectorDeg = 6.0;  // 60 sectors
constexpr double kPiHere = 3.14159265358979323846;

/// Signed difference of two angles in degrees, in (-180, 180].
double angle_diff_deg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

std::vector<Eigen::Vector3d> rotated(const std::vector<Eigen::Vector3d>& points, double yaw_degrees) {
  const Eigen::Isometry3d R = pose(0, 0, yaw_degrees);
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : points) out.push_back(R * p);
  return out;
}

TEST(ScanContext, RingKeyAndDistanceAreInvariantToYawAndTheShiftMeasuresIt) {
  const std::vector<Eigen::Vector3d> view = seen_from(street(5), Eigen::Isometry3d::Identity());
  const ScanContextOptions options;
  const ScanContext a = make_scan_context(view, options);
  int occupied = 0;
  for (float v : a.bins) occupied += v > 0.0f;
  ASSERT_GT(occupied, 50) << "the street must fill the descriptor";
  for (const double yaw : {60.0, 131.0, 180.0, -97.0}) {
    // The sensor turned by `yaw`: its view is the scene rotated by -yaw, and its frame's rotation in the
    // first one's is +yaw.
    const ScanContext b = make_scan_context(rotated(view, -yaw), options);
    double key_difference = 0.0;
    for (std::size_t r = 0; r < a.ring_key.size(); ++r)
      key_difference += std::abs(a.ring_key[r] - b.ring_key[r]);
    const bool whole_sectors = std::fmod(std::abs(yaw), kSectorDeg) == 0.0;
    if (whole_sectors) {
      EXPECT_LT(key_difference, 1e-5) << yaw;
    }
    EXPECT_LT(key_difference, 0.5) << yaw;  // 20 rings: under 0.025 each
    const ScanContextMatch m = compare_scan_contexts(b, a);
    EXPECT_LT(m.distance, whole_sectors ? 1e-6 : 0.25) << yaw;
    EXPECT_LE(std::abs(angle_diff_deg(m.yaw * 180.0 / kPiHere, yaw)), kSectorDeg) << yaw;
  }
}

TEST(ScanContext, DifferentPlacesAreFartherThanTheMatchThreshold) {
  const ScanContextOptions options;
  const ScanContext a = make_scan_context(seen_from(street(5), Eigen::Isometry3d::Identity()), options);
  const ScanContext same = make_scan_context(seen_from(street(5), pose(1.0, 0.5, 170.0)), options);
  const ScanContext other = make_scan_context(seen_from(street(6), Eigen::Isometry3d::Identity()), options);
  const MappingConfig config;
  EXPECT_LT(compare_scan_contexts(same, a).distance, config.loop_descriptor_max_distance);
  EXPECT_GT(compare_scan_contexts(other, a).distance, config.loop_descriptor_max_distance);
}

/// The revisit map of street_scene.hpp with every keyframe described.
PlaceDatabase describe(const TopoMap& map, const MappingConfig& config) {
  PlaceDatabase places(scan_context_options(config));
  for (const Keyframe& kf : map.keyframes) places.add(kf.id, kf.points_local);
  return places;
}

class ReverseRevisit : public ::testing::TestWithParam<double> {};

// Keyframe 40 comes back to keyframe 0's place the other way round (170 degrees), 1.8 m beside it. With
// the odometry 2.5 m off it is a position candidate as well; 30 m off it is the descriptor's alone.
TEST_P(ReverseRevisit, IsRetrievedByTheDescriptorAndVerifiedWithTheTruePose) {
  const double odometry_offset_m = GetParam();
  const std::vector<Eigen::Vector3d> scene = street(5);
  const Eigen::Isometry3d T_world_40 = pose(1.5, 1.0, 170.0);
  const TopoMap map = revisit(scene, scene, T_world_40, pose(odometry_offset_m, -1.5, 4.0));
  MappingConfig config;
  const PlaceDatabase places = describe(map, config);
  const std::vector<PlaceMatch> matches =
      places.matches(40, 40 - 30, 10, config.loop_descriptor_max_distance);
  ASSERT_FALSE(matches.empty());
  EXPECT_EQ(matches.front().keyframe, 0u);
  EXPECT_LE(std::abs(angle_diff_deg(matches.front().match.yaw * 180.0 / kPiHere, 170.0)), kSectorDeg);

  const bool far = odometry_offset_m > 20.0;
  EXPECT_EQ(loop_candidates(map, 40, config).empty(), far) << "position search radius 10 m + 2 % of 126 m";
  const std::vector<LoopCandidate> candidates = gather_loop_candidates(map, &places, 40, config);
  ASSERT_FALSE(candidates.empty());
  EXPECT_EQ(candidates.front().keyframe, 0u);
  EXPECT_TRUE(candidates.front().seed.from_descriptor);
  EXPECT_EQ(candidates.front().by_position, !far);

  LoopCheck check;
  const std::optional<LoopClosure> loop = verify_loop(map, 0, 40, candidates.front().seed, config, &check);
  ASSERT_TRUE(loop.has_value()) << check.why_rejected << " (score " << check.match_score << ", inliers "
                                << check.inlier_ratio << ", RMSE " << check.inlier_rmse << ")";
  EXPECT_LT((loop->T_old_new.translation() - T_world_40.translation()).norm(), 0.05);
  EXPECT_LT(rotation_error_deg(loop->T_old_new, T_world_40), 0.3);
  EXPECT_GE(check.inlier_ratio, config.loop_min_inlier_ratio);
  EXPECT_LE(check.inlier_rmse, config.loop_max_inlier_rmse);
}

INSTANTIATE_TEST_SUITE_P(OdometryOffsets, ReverseRevisit, ::testing::Values(2.5, 30.0));

TEST(PlaceRecognition, ADescriptorMatchOfADifferentPlaceIsRefusedByVerification) {
  // The descriptor's distance threshold opened to everything: verification alone must refuse.
  const TopoMap map = revisit(street(5), street(6), pose(1.5, 0.8, 10.0), pose(30.0, 0.5, 2.0));
  MappingConfig config;
  config.loop_descriptor_max_distance = 1.0;
  const PlaceDatabase places = describe(map, config);
  const std::vector<LoopCandidate> candidates = gather_loop_candidates(map, &places, 40, config);
  ASSERT_FALSE(candidates.empty());
  for (const LoopCandidate& c : candidates) {
    LoopCheck check;
    EXPECT_FALSE(verify_loop(map, c.keyframe, 40, c.seed, config, &check).has_value()) << c.keyframe;
  }
}

TEST(PlaceRecognition, TheCandidateBudgetIsHonouredBestFirst) {
  // Keyframes 0..9 all see the revisited place from a little apart; keyframe 40 comes back to it.
  const std::vector<Eigen::Vector3d> scene = street(5);
  TopoMap map = revisit(scene, scene, pose(1.5, 1.0, 170.0), pose(2.0, -1.5, 4.0));
  for (KeyframeId k = 1; k < 10; ++k) {
    map.keyframes[k].points_local = seen_from(scene, pose(0.3 * k, 0.0, 0.0));
    map.keyframes[k].T_world_keyframe = map.keyframes[k].T_world_keyframe_odometry = pose(0.3 * k, 0.0, 0.0);
  }
  MappingConfig config;
  const PlaceDatabase places = describe(map, config);
  ASSERT_GE(places.matches(40, 10, 10, config.loop_descriptor_max_distance).size(), 5u);
  for (const int budget : {1, 2, 3, 5}) {
    config.loop_max_verifications = budget;
    const std::vector<LoopCandidate> candidates = gather_loop_candidates(map, &places, 40, config);
    EXPECT_EQ(candidates.size(), static_cast<std::size_t>(budget));
    for (std::size_t i = 1; i < candidates.size(); ++i)
      EXPECT_LE(candidates[i - 1].seed.descriptor_distance, candidates[i].seed.descriptor_distance);
  }
  // Without descriptors every candidate is an exhaustive search: both budgets cap them.
  config.loop_max_candidates = 10;
  config.loop_max_verifications = 2;
  config.loop_max_exhaustive = 10;
  ASSERT_GE(loop_candidates(map, 40, config).size(), 5u);
  EXPECT_EQ(gather_loop_candidates(map, nullptr, 40, config).size(), 2u);
  config.loop_max_exhaustive = 1;
  const std::vector<LoopCandidate> one = gather_loop_candidates(map, nullptr, 40, config);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_FALSE(one.front().seed.from_descriptor);
  config.loop_max_exhaustive = 0;
  EXPECT_TRUE(gather_loop_candidates(map, nullptr, 40, config).empty());
}

TEST(RingKeyIndex, NearestFirstWithinTheIdLimit) {
  RingKeyIndex index(2);
  index.add(0, {0.0f, 0.0f});
  index.add(1, {1.0f, 0.0f});
  index.add(2, {0.1f, 0.0f});
  index.add(3, {0.0f, 0.0f});
  const auto found = index.nearest({0.0f, 0.0f}, 2, 2);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].second, 0u);
  EXPECT_EQ(found[1].second, 2u);
  EXPECT_THROW(index.add(4, {1.0f}), std::invalid_argument);
}

}  // namespace
}  // namespace topomap::mapping
