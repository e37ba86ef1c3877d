// Interrupting `topomap build` (SIGINT, SIGTERM, SIGKILL) leaves either the previous map or a complete,
// loadable map of what was processed so far, never a corrupted file. Each case starts the program on
// frames 0..349 of the end-to-end sequence (true poses), in an out folder that already holds a previous map
// (of frames 400..499), and signals it after a delay: a fraction of the wall time of an uninterrupted run of
// the same input. The delays only spread the signals over the run; what is asserted is the outcome, whatever
// the load of the machine made the program reach by then.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "mapping/mapfile/map_file.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tools/e2e_data.hpp"

namespace fs = std::filesystem;
namespace e2e = topomap::e2e;

namespace {

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Case {
  int signal;
  double fraction;  ///< of the wall time of an uninterrupted run
  std::string name;
};

/// How ctest names the case after its parameter (gtest_discover_tests appends it).
void PrintTo(const Case& c, std::ostream* os) {
  *os << (c.signal == SIGINT    ? "SIGINT"
          : c.signal == SIGTERM ? "SIGTERM"
                                : "SIGKILL")
      << " at " << static_cast<int>(c.fraction * 100.0 + 0.5) << "%";
}

std::vector<Case> cases() {
  std::vector<Case> out;
  // At once (before the program installs its handler), during startup, through the frames, near the end
  // (the last frames, the save) and after the end of the reference run.
  for (int sig : {SIGINT, SIGTERM})
    for (int percent : {0, 10, 30, 50, 70, 90, 120})
      out.push_back({sig, percent / 100.0, (sig == SIGINT ? "Sigint" : "Sigterm") + std::to_string(percent)});
  // SIGKILL cannot be handled: whenever it comes, the atomic save must leave one whole map or the other.
  std::mt19937 random(20240607);
  std::uniform_real_distribution<double> fraction(0.0, 1.2);
  for (int i = 0; i < 6; ++i) out.push_back({SIGKILL, fraction(random), "Sigkill" + std::to_string(i)});
  return out;
}

/// What the interrupted runs are compared with: the uninterrupted run of the same input, and the map
/// present in the out folder before the run.
class Interrupt : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new topomap::testing::TempDir();
    std::string error;
    root_ = e2e::prepared_folder({e2e::Part::interrupt}, scratch_->path(), &error);
    ASSERT_FALSE(root_.empty()) << error;
    full_ = new topomap::mapping::TopoMap(topomap::mapping::load_map((root_ / "short/map.topomap").string()));
    std::ifstream(root_ / "short.seconds") >> full_seconds_;
  }
  static void TearDownTestSuite() {
    delete full_;
    delete scratch_;
  }
  void SetUp() override {
    if (root_.empty() || !full_) GTEST_SKIP() << "the sequence or the reference maps could not be made";
  }
  static topomap::testing::TempDir* scratch_;
  static fs::path root_;
  static topomap::mapping::TopoMap* full_;
  static double full_seconds_;
};
topomap::testing::TempDir* Interrupt::scratch_ = nullptr;
fs::path Interrupt::root_;
topomap::mapping::TopoMap* Interrupt::full_ = nullptr;
double Interrupt::full_seconds_ = 0.0;

TEST_P(Interrupt, LeavesThePreviousMapOrACompleteOne) {
  const Case& c = GetParam();
  const topomap::testing::TempDir dir;
  const fs::path out = dir.path() / "out";
  const fs::path map_path = out / "map.topomap";
  fs::create_directories(out);
  fs::copy_file(root_ / "previous/map.topomap", map_path);
  const std::string previous = file_bytes(map_path);
  ASSERT_FALSE(previous.empty());
  const std::string full = file_bytes(root_ / "short/map.topomap");

  const std::string log = dir.file("build.log");
  const pid_t pid = e2e::spawn_topomap(e2e::short_build_args(root_, out), log);
  ASSERT_GT(pid, 0) << "cannot start " << e2e::topomap_program();
  std::this_thread::sleep_for(std::chrono::duration<double>(c.fraction * full_seconds_));
  ::kill(pid, c.signal);  // fails harmlessly when it has already exited (it is a zombie until waited for)
  const int status = e2e::wait_child(pid);
  ASSERT_NE(status, -1);
  const std::string context = "signal " + std::to_string(c.signal) + " after " +
                              std::to_string(c.fraction * full_seconds_) +
                              " s: " + e2e::describe_status(status) + "; output:\n" + file_bytes(log);
  SCOPED_TRACE(context);

  // The file present afterwards is the previous map, byte for byte, or a complete map that loads.
  ASSERT_TRUE(fs::exists(map_path));
  const std::string after = file_bytes(map_path);
  const bool unchanged = after == previous;
  if (!unchanged) {
    topomap::mapping::TopoMap map;
    ASSERT_NO_THROW(map = topomap::mapping::load_map(map_path.string()));
    // A map of what was processed: the keyframes of the full run up to the frame it stopped at.
    ASSERT_LE(map.keyframes.size(), full_->keyframes.size());
    for (std::size_t k = 0; k < map.keyframes.size(); ++k)
      EXPECT_EQ(map.keyframes[k].frame_index, full_->keyframes[k].frame_index) << "keyframe " << k;
    EXPECT_EQ(map.polytopes.size(), map.keyframes.size());
    std::cout << "outcome: " << e2e::describe_status(status) << ", a map of " << map.keyframes.size()
              << " of " << full_->keyframes.size() << " keyframes\n";
  } else {
    std::cout << "outcome: " << e2e::describe_status(status) << ", the previous map\n";
  }

  if (c.signal == SIGKILL) {
    // No chance to write: a new map can only be the one of the whole run, saved before the kill.
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), SIGKILL);
    } else {
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);  // it finished first
    }
    if (!unchanged) {
      EXPECT_TRUE(after == full) << "a new map after SIGKILL differs from the full run's";
    }
    // A kill between the temporary file and its rename may leave the temporary file; nothing else.
    return;
  }

  if (WIFSIGNALED(status)) {
    // Killed by the signal itself: it came before the program installed its handler, so before it
    // wrote anything.
    EXPECT_EQ(WTERMSIG(status), c.signal);
    EXPECT_TRUE(unchanged) << "killed by the signal, yet the map changed";
  } else {
    ASSERT_TRUE(WIFEXITED(status));
    const int code = WEXITSTATUS(status);
    ASSERT_TRUE(code == 130 || code == 0)
        << "exit code " << code
        << (file_bytes(log).find("could be read") != std::string::npos
                ? ": interrupted before its first frame, it reports that no frame could be read"
                : "");
    if (unchanged) {
      // Interrupted before its first frame: nothing to write, the previous map stays.
      EXPECT_EQ(code, 130);
      EXPECT_FALSE(fs::exists(out / "metrics.json"));
    } else {
      // The handler ran (130) or it finished first (0): either way it wrote the map, then its metrics.
      std::ifstream metrics_file(out / "metrics.json");
      const nlohmann::json metrics = nlohmann::json::parse(metrics_file, nullptr, false);
      ASSERT_FALSE(metrics.is_discarded());
      // Interrupted means frames were left unprocessed; the exit code and the metrics agree on it, whenever
      // the signal came.
      EXPECT_EQ(metrics["interrupted"].get<bool>(), code == 130);
      const topomap::mapping::TopoMap map = topomap::mapping::load_map(map_path.string());
      EXPECT_EQ(metrics["keyframes"].get<std::size_t>(), map.keyframes.size());
      EXPECT_LE(metrics["frames"].get<std::size_t>(), e2e::kShortLast + 1);
      EXPECT_GE(metrics["frames"].get<std::size_t>(), 1u);
      if (code == 0) {
        EXPECT_EQ(metrics["frames"].get<std::size_t>(), e2e::kShortLast + 1);
        EXPECT_TRUE(after == full) << "an uninterrupted run wrote a map that differs from the full run's";
      }
    }
  }
  // The temporary file of the atomic save does not outlive a run that ended by itself.
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".map.topomap.tmp"), std::string::npos)
        << "left over: " << entry.path();
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
