// The closed-stretch rule (loop_stretch_keyframes): after a loop is accepted, the next keyframes verify no
// candidate on the old stretch that loop already tied to theirs, forward or reverse; candidates on another
// stretch keep their place in the budget; 0 turns the rule off.
#include <gtest/gtest.h>

#include "mapping/place/loop_closure.hpp"
#include "street_scene.hpp"

namespace topomap::mapping {
namespace {

using Loops = std::vector<std::pair<KeyframeId, KeyframeId>>;

TEST(ClosedStretch, ForwardAndReverseRevisitsWithinTheWindowOnly) {
  const Loops accepted{{10, 100}};  // keyframe 100 tied to keyframe 10
  // Two keyframes later (d = 2), window 2: old keyframes 6..14 are the same stretch, either direction.
  EXPECT_TRUE(on_closed_stretch(accepted, 12, 102, 2)) << "forward revisit continues at 12";
  EXPECT_TRUE(on_closed_stretch(accepted, 8, 102, 2)) << "reverse revisit continues at 8";
  EXPECT_TRUE(on_closed_stretch(accepted, 14, 102, 2));
  EXPECT_TRUE(on_closed_stretch(accepted, 6, 102, 2));
  EXPECT_FALSE(on_closed_stretch(accepted, 15, 102, 2)) << "beyond d + window";
  EXPECT_FALSE(on_closed_stretch(accepted, 5, 102, 2));
  EXPECT_FALSE(on_closed_stretch(accepted, 40, 101, 2)) << "another stretch is verified";
  // Three keyframes after the loop the window has passed: verify again.
  EXPECT_FALSE(on_closed_stretch(accepted, 13, 103, 2));
  EXPECT_FALSE(on_closed_stretch(accepted, 12, 102, 0)) << "0 turns the rule off";
  EXPECT_FALSE(on_closed_stretch({}, 12, 102, 2));
}

TEST(ClosedStretch, OnlyTheRecentLoopsCount) {
  // Loops are accepted in keyframe order; an old loop far back does not reach, a recent one does.
  const Loops accepted{{40, 70}, {10, 100}};
  EXPECT_FALSE(on_closed_stretch(accepted, 40, 101, 2)) << "the loop at 70 is 31 keyframes back";
  EXPECT_TRUE(on_closed_stretch(accepted, 11, 101, 2));
}

/// Keyframes on a straight line every 2 m (odometry = estimate), empty clouds.
TopoMap line_of_keyframes(int count) {
  TopoMap map;
  for (int k = 0; k < count; ++k) {
    Keyframe kf;
    kf.id = static_cast<KeyframeId>(k);
    kf.T_world_keyframe = kf.T_world_keyframe_odometry = testing::pose(2.0 * k, 0.0, 0.0);
    map.keyframes.push_back(kf);
  }
  return map;
}

TEST(ClosedStretch, GatheringLeavesTheClosedStretchOutBeforeTheBudget) {
  TopoMap map = line_of_keyframes(100);
  // Keyframe 99 comes back next to keyframes 10..12 (x = 20..24 m).
  map.keyframes[99].T_world_keyframe = testing::pose(22.5, 1.0, 180.0);
  MappingConfig config;
  config.loop_min_keyframe_gap = 30;
  config.loop_search_radius = 3.0;
  config.loop_drift_fraction = 0.0;
  config.loop_max_candidates = 10;
  config.loop_max_exhaustive = 1;
  config.loop_max_verifications = 1;
  config.loop_stretch_keyframes = 2;
  // Without accepted loops, the nearest position candidate (11) is the one verified.
  std::vector<LoopCandidate> got = gather_loop_candidates(map, nullptr, 99, config);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].keyframe, 11u);
  // Keyframe 98 was tied to keyframe 11: 10..12 are that stretch, so nothing is left to verify here.
  const Loops accepted{{11, 98}};
  got = gather_loop_candidates(map, nullptr, 99, config, &accepted);
  EXPECT_TRUE(got.empty()) << "candidate " << (got.empty() ? 0 : got[0].keyframe);
  // A loop to another stretch (keyframe 50) leaves 10..12 to be verified, nearest first.
  const Loops elsewhere{{50, 98}};
  got = gather_loop_candidates(map, nullptr, 99, config, &elsewhere);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].keyframe, 11u);
  // With the rule off, the same candidate as without loops.
  config.loop_stretch_keyframes = 0;
  got = gather_loop_candidates(map, nullptr, 99, config, &accepted);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].keyframe, 11u);
}

}  // namespace
}  // namespace topomap::mapping
