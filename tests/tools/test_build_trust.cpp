// `topomap build` on bad input: scans that observed nothing, unusable frames, configurations out of range,
// frame ranges outside the sequence, outputs that cannot be written. Each is a clear error naming the file
// and the place (exit 1, the previous outputs byte-identical) or a skipped frame that is counted.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "tests/tools/build_case.hpp"

// A sanitizer reserves terabytes of address space for its shadow memory: no address-space limit there.
#if defined(__SANITIZE_ADDRESS__)
#define TOPOMAP_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TOPOMAP_TEST_ASAN 1
#endif
#endif

namespace topomap::build_case {
namespace {

nlohmann::json metrics_of(const std::string& out) {
  std::ifstream in(fs::path(out) / "metrics.json");
  return nlohmann::json::parse(in, nullptr, false);
}

std::string floats(std::size_t n, float value) {
  std::string b(n * 16, '\0');
  for (std::size_t i = 0; i < n * 4; ++i) std::memcpy(&b[4 * i], &value, 4);
  return b;
}

using BuildTrust = WithPreviousOutputs;

/// A scan that measured nothing (or too little) would give a box-sized "free" polytope: every such
/// sequence is refused, and names the frame, its file and why.
TEST_F(BuildTrust, ScansThatObservedTooLittleNeverReplaceAMap) {
  Points half;  // 1300 points, all within 60 degrees of straight ahead: 13 of 36 azimuth sectors
  for (const auto& p : room_scan(6.0, 4000))
    if (p.x() > 3.0) half.push_back(p);
  const std::vector<std::pair<std::string, Scan>> cases = {
      {"empty", bytes("")},
      {"nan", bytes(floats(2000, std::numeric_limits<float>::quiet_NaN()))},
      {"zeros", bytes(floats(5000, 0.0f))},
      {"few", points(room_scan(6.0, 999))},
      {"one-sided", points(half)},
      {"inf", bytes(floats(3000, std::numeric_limits<float>::infinity()))},
  };
  for (const auto& [name, scan] : cases) {
    SCOPED_TRACE(name);
    const fs::path seq = dir_.path() / name;
    write_sequence(seq, {scan, scan, scan});
    const Outcome o = run({"build", seq.string(), "--out", out(), "--quiet"}, dir_);
    expect_refused(o, "no polytope was made from " + seq.string());
    EXPECT_NE(o.output.find("frame 0 (" + (seq / "velodyne/000000.bin").string() + "): observed too little"),
              std::string::npos)
        << o.output;
  }
}

TEST_F(BuildTrust, UnusableFramesAreSkippedCountedAndNamed) {
  Points some_nan = room_scan();
  for (int k = 0; k < 10; ++k) some_nan.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  write_sequence(dir_.path() / "mixed", {points(room_scan()), bytes(""), points(some_nan),
                                         bytes(std::string(17, 'x')), points(room_scan())});
  const Outcome o = run({"build", dir_.file("mixed"), "--out", out(), "--quiet"}, dir_);
  ASSERT_TRUE(o.exited(0)) << o.describe();
  const nlohmann::json m = metrics_of(out());
  EXPECT_EQ(m["frames"], 3);
  EXPECT_EQ(m["frames_unobserved"], 1);
  EXPECT_EQ(m["unreadable_frames"], 1);
  EXPECT_EQ(m["dropped_nonfinite_points"], 10);
  EXPECT_EQ(m["polytopes"], m["keyframes"]);
  EXPECT_NE(
      o.output.find("skipped frame 1 (" + dir_.file("mixed/velodyne/000001.bin") + "): observed too little"),
      std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("skipped 2 of 5 frames"), std::string::npos) << o.output;
}

/// A 2 TB sparse scan: refused by the reader or, where it tries, a bad_alloc that costs that frame only.
/// The child runs with a 4 GB address-space limit so that no machine ever tries to read it (a sanitizer
/// needs its shadow memory: there the reader's own size check is what is tested).
TEST_F(BuildTrust, AnOversizedFrameCostsThatFrameOnly) {
  write_sequence(dir_.path() / "huge", {points(room_scan()), bytes(""), points(room_scan())});
  const std::string huge = dir_.file("huge/velodyne/000001.bin");
  ASSERT_EQ(::truncate(huge.c_str(), 2LL << 40), 0) << "cannot make a sparse file here";
  std::string command = e2e::topomap_program() + " build " + dir_.file("huge") + " --out " + out() +
                        " --quiet > " + dir_.file("huge.log") + " 2>&1";
#ifndef TOPOMAP_TEST_ASAN
  command = "ulimit -v 4000000; " + command;  // KiB: about 4 GB
#endif
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(("sh -c '" + command + "'").c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string output = file_bytes(dir_.file("huge.log"));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  EXPECT_LT(seconds, 10.0);
  const nlohmann::json m = metrics_of(out());
  EXPECT_EQ(m["frames"], 2);
  EXPECT_EQ(m["unreadable_frames"].get<int>() + m["frames_out_of_memory"].get<int>(), 1) << m.dump();
  EXPECT_NE(output.find("skipped frame 1"), std::string::npos) << output;
  EXPECT_NE(output.find("000001.bin"), std::string::npos) << output;
}

/// Observed scans, but a configuration with which every polytope fails: an error, not an empty map.
TEST_F(BuildTrust, EveryPolytopeFailingIsAnError) {
  write_sequence(dir_.path() / "close", {points(room_scan(1.0)), points(room_scan(1.0))});
  const std::string config = dir_.write("close.yaml", "robot_radius: 1.2\n");
  const Outcome o = run({"build", dir_.file("close"), "--out", out(), "--config", config, "--quiet"}, dir_);
  expect_refused(o, "2 polytope generations failed");
  EXPECT_NE(o.output.find("first: frame 0: "), std::string::npos) << o.output;
}

struct ConfigCase {
  std::string yaml, expected;
};

TEST_F(BuildTrust, ConfigurationsOutOfRangeAreRefusedWithFileLineKeyAndRange) {
  const std::vector<ConfigCase> cases = {
      {"voxel_size: 0.3\nexit_margin: .inf\n",
       "c.yaml:2: exit_margin must be a finite number in [0, 100] m; found inf"},
      {"polytope_radius_factor: 1e300\n",
       "c.yaml:1: polytope_radius_factor must be a finite number in (0.5, 100]"},
      {"voxel_size: .nan\n", "c.yaml:1: voxel_size must be a finite number in [0.01, 10] m; found nan"},
      {"box_min: [-10, 1, -1]\n", "c.yaml:1: box_min y must be a finite number in [-1000, 0) m; found 1"},
      {"robot_radius: 5\n",
       "c.yaml:1: robot_radius must be less than the distance from the sensor to the nearest"},
      {"keyframe_min_azimuth_coverage: 1.5\n",
       "c.yaml:1: keyframe_min_azimuth_coverage must be a finite number in [0, 1]"},
      {"solver_threads: 0\n", "c.yaml:1: solver_threads must be an integer in [1, 256]; found 0"},
      {"loop_loss: cauchy\nloop_loss: huber\n", "c.yaml:2: 'loop_loss' given twice"},
      {"voxel_size: [1\n", "c.yaml:2: not valid YAML"},
      {"- 1\n- 2\n", "c.yaml:1: expected a map of key: value"},
      {std::string("\x00\x01\xff\xfe", 4), "c.yaml"},
  };
  write_sequence(dir_.path() / "seq", {points(room_scan())});
  for (const auto& c : cases) {
    SCOPED_TRACE(c.yaml);
    const std::string config = dir_.write("c.yaml", c.yaml);
    expect_refused(run({"build", dir_.file("seq"), "--out", out(), "--config", config, "--quiet"}, dir_),
                   config.substr(0, config.size() - 6) + c.expected);
  }
}

TEST_F(BuildTrust, AConfigurationThatIsAFifoIsRefusedWithoutBlocking) {
  const std::string fifo = dir_.file("fifo.yaml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  write_sequence(dir_.path() / "seq", {points(room_scan())});
  const Outcome o = run({"build", dir_.file("seq"), "--out", out(), "--config", fifo, "--quiet"}, dir_);
  EXPECT_FALSE(o.exited(0)) << o.describe();
  EXPECT_NE(o.output.find(fifo), std::string::npos) << o.describe();
  EXPECT_TRUE(snapshot(out()) == previous_);
  EXPECT_LT(o.seconds, 10.0);
}

TEST_F(BuildTrust, FrameRangesOutsideTheSequenceSayHowManyFramesItHas) {
  const std::string seq = dir_.file("good");
  expect_refused(run({"build", seq, "--out", out(), "--first", "6", "--quiet"}, dir_),
                 "--first 6: " + seq + " has 3 frames (0..2)");
  expect_refused(run({"build", seq, "--out", out(), "--last", "3", "--quiet"}, dir_),
                 "--last 3: " + seq + " has 3 frames (0..2)");
  expect_refused(run({"build", seq, "--out", out(), "--first", "2", "--last", "1", "--quiet"}, dir_),
                 "--first 2 is after --last 1");
  // Not a frame number at all: refused while parsing, before anything is read.
  for (const char* bad : {"-1", "1e30", "99999999999999999999", "3.5", "nan"}) {
    const Outcome o = run({"build", seq, "--out", out(), "--first", bad, "--quiet"}, dir_);
    EXPECT_FALSE(o.exited(0)) << o.describe();
    EXPECT_NE(o.output.find(std::string("'") + bad + "' is not a frame number"), std::string::npos)
        << o.describe();
    EXPECT_TRUE(snapshot(out()) == previous_);
  }
}

/// An output path that cannot be replaced is found before any frame is read, not after a long run.
TEST_F(BuildTrust, AnOutputThatCannotBeWrittenIsAnErrorNamingIt) {
  const std::string metrics = dir_.file("out/metrics.json");
  fs::remove(metrics);
  fs::create_directories(metrics);
  previous_.erase("metrics.json");
  expect_refused(run({"build", dir_.file("good"), "--out", out(), "--quiet"}, dir_),
                 metrics + " exists and is not a regular file (a directory)");
  const std::string file = dir_.write("plain", "x");
  const Outcome o = run({"build", dir_.file("good"), "--out", file, "--quiet"}, dir_);
  EXPECT_TRUE(o.exited(1)) << o.describe();
  EXPECT_NE(o.output.find("--out " + file + " exists and is not a folder"), std::string::npos) << o.output;
  EXPECT_EQ(file_bytes(file), "x");
}

}  // namespace
}  // namespace topomap::build_case
