#pragma once
/// \file
/// Small hand-made sequences for the trust tests of `topomap build`: a few frames of a cylindrical room
/// written with io, identity-rotation poses along x, and an output folder that already holds the outputs
/// of a good build, so that a test can check that a failed run left them byte-identical.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "io/kitti_sequence.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tools/e2e_data.hpp"

namespace topomap::build_case {

namespace fs = std::filesystem;
using Points = std::vector<Eigen::Vector3d>;

/// 1500 points on a cylinder of radius 6 m around the sensor, z in [-1.4, 1.4] m (lidar frame): every
/// azimuth observed, more than the default 1000 points, a polytope in a few milliseconds.
inline Points room_scan(double radius = 6.0, std::size_t n = 1500) {
  Points points;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.399963229728653 * static_cast<double>(i);  // golden angle, radians
    const double z = -1.4 + 2.8 * static_cast<double>(i) / static_cast<double>(n - 1);
    points.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
  return points;
}

inline std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Every file of a folder (not recursive) with its bytes.
inline std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file()) files[e.path().filename().string()] = file_bytes(e.path());
  return files;
}

/// A scan file's content: points (written as KITTI float32) or raw bytes.
struct Scan {
  std::optional<Points> points;
  std::string bytes;
};
inline Scan points(Points p) {
  return {std::move(p), {}};
}
inline Scan bytes(std::string b) {
  return {std::nullopt, std::move(b)};
}

/// Writes `dir/velodyne/NNNNNN.bin` for each scan and `dir/poses.txt` (frame i at x = 0.2 i m).
inline void write_sequence(const fs::path& dir, const std::vector<Scan>& scans) {
  fs::create_directories(dir / "velodyne");
  std::ofstream poses(dir / "poses.txt");
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const std::string path = io::scan_path(dir.string(), i);
    if (scans[i].points) {
      io::PointCloud cloud;
      cloud.points = *scans[i].points;
      io::write_kitti_bin(path, cloud);
    } else {
      std::ofstream(path, std::ios::binary) << scans[i].bytes;
    }
    poses << "1 0 0 " << 0.2 * static_cast<double>(i) << " 0 1 0 0 0 0 1 0\n";
  }
}

/// How a run ended, what it printed and how long it took.
struct Outcome {
  int status = -1;
  std::string output;
  double seconds = 0.0;
  bool exited(int code) const { return status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == code; }
  std::string describe() const {
    return e2e::describe_status(status) + " after " + std::to_string(seconds) + " s; output:\n" + output;
  }
};

/// Runs `topomap ARGS...` to its end.
inline Outcome run(const std::vector<std::string>& args, const testing::TempDir& dir) {
  const std::string log = dir.file("run.log");
  fs::remove(log);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = e2e::spawn_topomap(args, log);
  Outcome out;
  out.status = pid < 0 ? -1 : e2e::wait_child(pid);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.output = file_bytes(log);
  return out;
}

/// A scratch folder with a good sequence (`good/`, 3 room frames) and its outputs in `out/`, made by a
/// successful build: the "previous map" a failed run must leave untouched.
class WithPreviousOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    write_sequence(dir_.path() / "good", {points(room_scan()), points(room_scan()), points(room_scan())});
    const Outcome made = run({"build", dir_.file("good"), "--out", out(), "--quiet"}, dir_);
    ASSERT_TRUE(made.exited(0)) << made.describe();
    previous_ = snapshot(out());
    ASSERT_EQ(previous_.size(), 8u) << "map, config, metrics, four trajectories and the manifest";
  }
  std::string out() const { return dir_.file("out"); }
  /// The run failed with exit code 1, said `expected` (and what else is asserted by the caller), and left
  /// every previous output byte-identical, within 10 s.
  void expect_refused(const Outcome& o, const std::string& expected) const {
    EXPECT_TRUE(o.exited(1)) << o.describe();
    EXPECT_NE(o.output.find("topomap build: error: "), std::string::npos) << o.describe();
    EXPECT_NE(o.output.find(expected), std::string::npos) << "expected '" << expected << "' in\n"
                                                          << o.describe();
    EXPECT_TRUE(snapshot(out()) == previous_) << "the previous outputs changed";
    EXPECT_LT(o.seconds, 10.0);
  }
  testing::TempDir dir_;
  std::map<std::string, std::string> previous_;
};

}  // namespace topomap::build_case
