// SIGINT and SIGTERM during `topomap build`: the first stops every phase (frames, evaluation) and never
// replaces the previous map with one that has no polytope; the second ends the process at once.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/tools/build_case.hpp"
#include "tools/build_signals.hpp"

namespace topomap::build_case {
namespace {

/// From the signal to the end of the process, seconds: the run must stop at its next check, not finish
/// its frames or its evaluation. AddressSanitizer makes every step 2-3 times slower, and ctest -j2 runs
/// another test beside this one on 2 cores (3.2 s was seen there once): the bound is wider in that build.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kPromptSeconds = 6.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double kPromptSeconds = 6.0;
#else
constexpr double kPromptSeconds = 2.0;
#endif
#else
constexpr double kPromptSeconds = 2.0;
#endif

TEST(BuildSignals, TheFirstSignalAsksToStopTheSecondEndsTheProcess) {
  EXPECT_EXIT(
      {
        tools::install_stop_handlers();
        if (tools::stop_requested()) std::_Exit(2);
        raise(SIGINT);
        if (!tools::stop_requested()) std::_Exit(3);
        std::fprintf(stderr, "survived the first signal\n");
        raise(SIGTERM);  // the other signal too: whichever comes second ends the process
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGTERM), "survived the first signal");
}

/// `count` scans that observed nothing after `head`: a stretch of frames that are read and skipped, during
/// which a signal reliably arrives (the test waits for the first of them to be named on the console).
std::vector<Scan> with_empty_tail(std::vector<Scan> head, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) head.push_back(bytes(""));
  return head;
}

/// Starts `topomap ARGS`, waits until its output contains `marker`, sends SIGINT and waits for the end.
/// `after_signal` is the time from the signal to the end, seconds.
Outcome interrupt_when(const std::vector<std::string>& args, const testing::TempDir& dir,
                       const std::string& marker, double* after_signal) {
  const std::string log = dir.file("interrupt.log");
  const pid_t pid = e2e::spawn_topomap(args, log);
  Outcome out;
  if (pid < 0) return out;
  const auto start = std::chrono::steady_clock::now();
  while (file_bytes(log).find(marker) == std::string::npos &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(10))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const auto signalled = std::chrono::steady_clock::now();
  ::kill(pid, SIGINT);
  out.status = e2e::wait_child(pid);
  const auto end = std::chrono::steady_clock::now();
  *after_signal = std::chrono::duration<double>(end - signalled).count();
  out.seconds = std::chrono::duration<double>(end - start).count();
  out.output = file_bytes(log);
  return out;
}

using BuildInterrupt = WithPreviousOutputs;

TEST_F(BuildInterrupt, BeforeTheFirstPolytopeThePreviousOutputsStay) {
  write_sequence(dir_.path() / "late", with_empty_tail({}, 2500));
  double after = 0.0;
  const Outcome o = interrupt_when({"build", dir_.file("late"), "--out", out(), "--quiet"}, dir_,
                                   "skipped frame 1 ", &after);
  EXPECT_TRUE(o.exited(130)) << o.describe();
  EXPECT_NE(o.output.find("interrupted before the first polytope: nothing written"), std::string::npos)
      << o.describe();
  EXPECT_TRUE(snapshot(out()) == previous_) << "the previous outputs changed";
  EXPECT_LT(after, kPromptSeconds);
}

/// A sequence with ground truth (poses.txt, world_surface.ply) built from --poses, so that the
/// evaluation runs after the frames.
void write_evaluated_sequence(const fs::path& dir, std::size_t empty_frames) {
  write_sequence(dir, with_empty_tail({points(room_scan())}, empty_frames));
  std::ofstream ply(dir / "world_surface.ply");
  const Points surface = room_scan(6.5, 3000);
  ply << "ply\nformat ascii 1.0\nelement vertex " << surface.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const auto& p : surface) ply << p.x() << " " << p.y() << " " << p.z() << "\n";
}

TEST_F(BuildInterrupt, AfterAPolytopeTheMapIsWrittenAndTheEvaluationSkipped) {
  // Uninterrupted, the same kind of sequence is evaluated: the figures the interrupted run leaves out.
  write_evaluated_sequence(dir_.path() / "short", 2);
  const std::string short_seq = dir_.file("short");
  const Outcome whole =
      run({"build", short_seq, "--poses", short_seq + "/poses.txt", "--out", dir_.file("whole"), "--quiet"},
          dir_);
  ASSERT_TRUE(whole.exited(0)) << whole.describe();
  std::ifstream whole_metrics(dir_.path() / "whole/metrics.json");
  const nlohmann::json evaluated = nlohmann::json::parse(whole_metrics, nullptr, false);
  ASSERT_TRUE(evaluated.contains("ate_keyframes_odometry_m") && evaluated.contains("gt_points_inside_after"))
      << evaluated.dump();

  write_evaluated_sequence(dir_.path() / "long", 2500);
  const std::string seq = dir_.file("long");
  double after = 0.0;
  const Outcome o = interrupt_when({"build", seq, "--poses", seq + "/poses.txt", "--out", out(), "--quiet"},
                                   dir_, "skipped frame 1 ", &after);
  EXPECT_TRUE(o.exited(130)) << o.describe();
  EXPECT_NE(o.output.find("ground-truth evaluation skipped: interrupted"), std::string::npos) << o.describe();
  EXPECT_LT(after, kPromptSeconds) << o.describe();
  std::ifstream metrics_file(fs::path(out()) / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(metrics_file, nullptr, false);
  ASSERT_FALSE(m.is_discarded());
  EXPECT_TRUE(m["interrupted"].get<bool>());
  EXPECT_EQ(m["polytopes"], 1);
  EXPECT_FALSE(m.contains("ate_keyframes_odometry_m"));
  EXPECT_FALSE(m.contains("gt_points_inside_after"));
  EXPECT_LT(m["frames_unobserved"].get<int>(), 2500);  // it stopped inside the empty stretch
}

}  // namespace
}  // namespace topomap::build_case
