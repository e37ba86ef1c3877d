// Ground-truth figures of metrics.json on hand-made trajectories: all-frame and keyframe ATE of known
// value, the truth of a right and of a false loop, and the revisit segments of a known revisit.
#include <gtest/gtest.h>

#include <cmath>

#include "mapping/pipeline/evaluation.hpp"
#include "mapping/pipeline/evaluation_metrics.hpp"
#include "mapping/pipeline/evaluation_trajectory.hpp"
#include "mapping/pipeline/revisit.hpp"

namespace topomap::mapping {
namespace {

Eigen::Isometry3d at(double x, double y, double yaw = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

/// Truth: 1 m a frame along x. Odometry: the same, but every frame from 1 on 1 m off in y.
struct Straight {
  std::size_t n = 10;
  io::Poses truth, odometry;
  std::vector<std::size_t> frames;
  Straight() {
    for (std::size_t i = 0; i < n; ++i) {
      truth.push_back(at(static_cast<double>(i), 0.0));
      odometry.push_back(at(static_cast<double>(i), i == 0 ? 0.0 : 1.0));
      frames.push_back(i);
    }
  }
  /// Keyframes at frames 0 and 5; keyframe 1 optimised back onto the truth (1 m in -y).
  TopoMap map() const {
    TopoMap m;
    for (std::size_t f : {std::size_t{0}, std::size_t{5}}) {
      Keyframe kf;
      kf.id = static_cast<KeyframeId>(m.keyframes.size());
      kf.frame_index = f;
      kf.T_world_keyframe_odometry = odometry[f];
      kf.T_world_keyframe = truth[f];
      m.keyframes.push_back(kf);
    }
    return m;
  }
};

TEST(FrameAte, IsTheRmseOverEveryFrameAfterMatchingTheFirst) {
  const Straight s;
  // 9 of 10 frames 1 m off.
  EXPECT_NEAR(ate_frames_rmse(s.frames, s.odometry, s.truth), std::sqrt(0.9), 1e-12);
  EXPECT_NEAR(ate_frames_rmse(s.frames, s.truth, s.truth), 0.0, 1e-12);
  // Matching the first pose: a rigidly moved estimate has no error.
  io::Poses moved;
  for (const auto& T : s.truth) moved.push_back(at(7.0, -3.0, 0.4) * T);
  EXPECT_NEAR(ate_frames_rmse(s.frames, moved, s.truth), 0.0, 1e-9);
  EXPECT_THROW(ate_frames_rmse({0, 1}, s.truth, s.truth), std::invalid_argument);
  EXPECT_THROW(ate_frames_rmse({0, 99}, io::Poses(2, Eigen::Isometry3d::Identity()), s.truth),
               std::out_of_range);
}

TEST(FrameAte, OptimisedFramesFollowTheCorrectionOfTheirKeyframe) {
  const Straight s;
  const TopoMap map = s.map();
  const io::Poses optimised = frame_poses(map, s.frames, s.odometry, PoseSet::optimised);
  for (std::size_t i = 0; i < 5; ++i)  // keyframe 0's correction is the identity
    EXPECT_TRUE(optimised[i].isApprox(s.odometry[i], 1e-12)) << i;
  for (std::size_t i = 5; i < 10; ++i)  // keyframe 1 moved 1 m in -y: frames 5-9 land on the truth
    EXPECT_TRUE(optimised[i].isApprox(s.truth[i], 1e-12)) << i;
  EXPECT_NEAR(ate_frames_rmse(s.frames, optimised, s.truth), std::sqrt(0.4), 1e-12);  // frames 1-4
  // Keyframes only: keyframe 1 is 1 m off under odometry, on the truth once optimised.
  EXPECT_NEAR(ate_rmse(map, s.truth, PoseSet::odometry), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(ate_rmse(map, s.truth, PoseSet::optimised), 0.0, 1e-12);
}

TEST(FrameAte, OptimisedFramesTakeTheOdometryCalibrationOfTheirMotionSinceTheKeyframe) {
  const Straight s;
  const TopoMap map = s.map();
  const double scale = 1.02, yaw_per_m = 1e-3;
  const io::Poses optimised = frame_poses(map, s.frames, s.odometry, PoseSet::optimised, scale, yaw_per_m);
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    const Keyframe& kf = map.keyframes[i < 5 ? 0 : 1];  // the last keyframe at or before frame i
    Eigen::Isometry3d motion = kf.T_world_keyframe_odometry.inverse() * s.odometry[i];
    const double turn = yaw_per_m * motion.translation().norm();
    motion.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * motion.linear();
    motion.translation() *= scale;
    EXPECT_TRUE(optimised[i].isApprox(kf.T_world_keyframe * motion, 1e-12)) << i;
  }
  // At a keyframe's own frame the motion is the identity: the keyframe's optimised pose.
  EXPECT_TRUE(optimised[5].isApprox(map.keyframes[1].T_world_keyframe, 1e-12));
}

TEST(LoopTruth, MeasuresEachLoopAgainstTheTrueRelativePose) {
  const Straight s;
  TopoMap map = s.map();
  std::vector<LoopTruth> loops = loop_truth(map, {{0, 1}}, s.truth);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].old_frame, 0u);
  EXPECT_EQ(loops[0].new_frame, 5u);
  EXPECT_NEAR(loops[0].true_distance_m, 5.0, 1e-12);
  EXPECT_NEAR(loops[0].error_m, 0.0, 1e-12);
  // A false loop: the optimised keyframe 1 is 3 m and 10 degrees off its true pose relative to keyframe 0.
  map.keyframes[1].T_world_keyframe = s.truth[5] * at(0.0, 3.0, 10.0 * 3.14159265358979323846 / 180.0);
  loops = loop_truth(map, {{0, 1}}, s.truth);
  EXPECT_NEAR(loops[0].error_m, 3.0, 1e-9);
  EXPECT_NEAR(loops[0].error_deg, 10.0, 1e-9);
  EXPECT_NEAR(loops[0].error_xy_m, 3.0, 1e-9);
  EXPECT_NEAR(loops[0].error_z_m, 0.0, 1e-9);
  // 0.8 m too high: all of it vertical.
  map.keyframes[1].T_world_keyframe = s.truth[5] * Eigen::Translation3d(0.0, 0.0, 0.8);
  loops = loop_truth(map, {{0, 1}}, s.truth);
  EXPECT_NEAR(loops[0].error_z_m, 0.8, 1e-9);
  EXPECT_NEAR(loops[0].error_xy_m, 0.0, 1e-9);
  EXPECT_THROW(loop_truth(map, {{0, 2}}, s.truth), std::out_of_range);
}

/// A 100 m x 50 m rectangle driven 1 m a frame, then its first 40 m again (frames 300-339).
io::Poses rectangle_and_again() {
  io::Poses poses;
  const auto leg = [&poses](Eigen::Vector2d from, Eigen::Vector2d to) {
    const int n = static_cast<int>(std::lround((to - from).norm()));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d p = from + (to - from) * k / n;
      poses.push_back(at(p.x(), p.y()));
    }
  };
  leg({0, 0}, {100, 0});
  leg({100, 0}, {100, 50});
  leg({100, 50}, {0, 50});
  leg({0, 50}, {0, 0});
  leg({0, 0.5}, {40, 0.5});  // half a metre beside the first pass
  return poses;
}

TEST(RevisitSegments, FindTheStretchDrivenAgainAndCountItsLoops) {
  const io::Poses truth = rectangle_and_again();
  ASSERT_EQ(truth.size(), 340u);
  std::vector<std::size_t> frames(truth.size());
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = i;
  std::vector<RevisitSegment> segments = revisit_segments(frames, truth);
  // Frames 295-299 of the last leg come within 5 m of frame 0 too: one segment from 295 to 339.
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments[0].first_frame, 295u);
  EXPECT_EQ(segments[0].last_frame, 339u);
  // Keyframes every 10 frames; a loop to keyframe 31 (frame 310) closes it, one to keyframe 20 does not.
  std::vector<std::size_t> keyframe_frames;
  for (std::size_t f = 0; f < truth.size(); f += 10) keyframe_frames.push_back(f);
  count_segment_loops(segments, keyframe_frames, {{0, 20}, {1, 31}});
  EXPECT_EQ(segments[0].loops, 1u);
  // A shorter revisit (15 m) is a crossing, not a segment.
  std::vector<std::size_t> short_frames(frames.begin(), frames.begin() + 315);
  EXPECT_TRUE(revisit_segments(short_frames, truth, {5.0, 100.0, 20, 25.0}).empty());
}

TEST(TrajectoryTruthMetrics, SaysWhatEachFigureIs) {
  const Straight s;
  TopoMap map = s.map();
  FrameRun run;
  run.frames = s.frames;
  run.T_odom = s.odometry;
  nlohmann::json m;
  add_trajectory_truth_metrics(m, map, run, {{0, 1}}, s.truth);
  EXPECT_NEAR(m["ate_frames_odometry_m"].get<double>(), std::sqrt(0.9), 1e-12);
  EXPECT_NEAR(m["ate_frames_optimized_m"].get<double>(), std::sqrt(0.4), 1e-12);
  EXPECT_NEAR(m["ate_keyframes_odometry_m"].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(m["ate_keyframes_optimized_m"].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(m["loops_false"], 0);
  EXPECT_EQ(m["revisit_segments"], 0);  // a straight line revisits nothing
  ASSERT_EQ(m["loop_truth"].size(), 1u);
  EXPECT_EQ(m["loop_truth"][0]["frames"], nlohmann::json({0, 5}));
  map.keyframes[1].T_world_keyframe = s.truth[5] * at(0.0, 1.5);  // 1.5 m off: a false loop
  add_trajectory_truth_metrics(m, map, run, {{0, 1}}, s.truth);
  EXPECT_EQ(m["loops_false"], 1);
  EXPECT_NEAR(m["loop_max_error_m"].get<double>(), 1.5, 1e-9);
  EXPECT_GT(peak_rss_mb(), 1.0);
}

}  // namespace
}  // namespace topomap::mapping
