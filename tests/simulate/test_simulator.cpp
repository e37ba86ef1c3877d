// A simulated sequence: reads back through io/, its points lie on the world's surface, and it is the same
// for the same seed whatever the number of threads.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "io/kitti_sequence.hpp"
#include "tools/simulate/lidar.hpp"
#include "tools/simulate/simulator.hpp"
#include "tools/simulate/trajectory.hpp"

#include <unistd.h>

namespace topomap::simulate {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kFrames = 12;

/// A folder of this process's own: ctest runs the tests of one suite in parallel processes.
std::string fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("topomap_test_simulator_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

SimulationOptions loop_options(const std::string& dir, std::uint64_t seed = 3, unsigned threads = 2) {
  SimulationOptions options;
  options.out_dir = dir;
  options.frames = kFrames;
  options.first = 40;
  options.trajectory_path = kBuiltinTrajectory;
  options.seed = seed;
  options.threads = threads;
  options.surface_spacing = 0.5;
  return options;
}

/// The trajectory of loop_options: built-in loop frames 40.., re-based at frame 40.
io::Poses loop_truth() {
  const io::Poses loop = builtin_loop_trajectory(40 + kFrames);
  io::Poses out;
  for (std::size_t i = 40; i < loop.size(); ++i) out.push_back(loop[40].inverse() * loop[i]);
  return out;
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class SimulatedSequence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(fresh_dir("main"));
    summary_ = new SimulationSummary(simulate_sequence(loop_options(*dir_)));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete summary_;
  }
  static std::string* dir_;
  static SimulationSummary* summary_;
};
std::string* SimulatedSequence::dir_ = nullptr;
SimulationSummary* SimulatedSequence::summary_ = nullptr;

TEST_F(SimulatedSequence, ReadsBackThroughIoWithTheGroundTruthPoses) {
  const io::KittiSequence sequence(*dir_);
  ASSERT_EQ(sequence.size(), kFrames);
  EXPECT_TRUE(sequence.notes().empty());
  ASSERT_TRUE(sequence.calibration().has_value());
  EXPECT_TRUE(sequence.calibration()->T_cam0_velo.isApprox(kitti00_calibration().T_cam0_velo, 1e-9));
  const io::Poses truth = loop_truth();
  ASSERT_EQ(sequence.lidar_poses().size(), kFrames);
  for (std::size_t i = 0; i < kFrames; ++i) {
    EXPECT_LT((sequence.lidar_poses()[i].matrix() - truth[i].matrix()).norm(), 1e-6) << "frame " << i;
    EXPECT_NEAR(sequence.times()[i], 0.1 * static_cast<double>(i), 1e-6);
  }
  // poses.txt itself is in the camera frame, not the lidar frame.
  const io::Poses cam = io::read_kitti_poses((fs::path(*dir_) / "poses.txt").string());
  EXPECT_GT((cam[5].matrix() - truth[5].matrix()).norm(), 1.0);
}

TEST_F(SimulatedSequence, ScansAreFiniteWithinRangeAndMostlyGroundAtSensorHeight) {
  const io::KittiSequence sequence(*dir_);
  const LidarModel lidar = LidarModel::vlp16();
  std::size_t total = 0;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const io::Frame frame = sequence.read(i);
    ASSERT_GT(frame.cloud.points.size(), 5000u) << "frame " << i;
    ASSERT_LE(frame.cloud.points.size(), lidar.rays_per_scan());
    EXPECT_EQ(frame.cloud.dropped_nonfinite, 0u);
    std::size_t at_ground_height = 0;
    for (std::size_t k = 0; k < frame.cloud.points.size(); ++k) {
      const double range = frame.cloud.points[k].norm();
      ASSERT_GE(range, lidar.min_range);
      ASSERT_LE(range, lidar.max_range);
      ASSERT_GE(frame.cloud.intensity[k], 0.0f);
      ASSERT_LE(frame.cloud.intensity[k], 1.0f);
      // Flat loop: ground 1.73 m below the sensor; the four lowest beams reach it 6.5 to 11 m away.
      if (frame.cloud.points[k].head<2>().norm() < 12.0 && std::abs(frame.cloud.points[k].z() + 1.73) < 0.1) {
        ++at_ground_height;
      }
    }
    EXPECT_GT(at_ground_height, 1000u) << "frame " << i;
    total += frame.cloud.points.size();
  }
  EXPECT_EQ(total, summary_->points);
}

TEST_F(SimulatedSequence, EveryPointLiesOnTheWorldSurfaceAlongItsRay) {
  const io::KittiSequence sequence(*dir_);
  const SimulationOptions options = loop_options(*dir_);
  const Bvh mesh = world_mesh(simulated_world(loop_truth(), options));
  const double noise = LidarModel::vlp16().range_noise;
  for (std::size_t i : {std::size_t{0}, kFrames - 1}) {
    const io::Frame frame = sequence.read(i);
    const Eigen::Isometry3d T = *frame.T_world_lidar;
    std::size_t far_off = 0;
    for (const Eigen::Vector3d& p_lidar : frame.cloud.points) {
      const Eigen::Vector3d direction = T.linear() * p_lidar.normalized();
      const auto hit = mesh.intersect(T.translation(), direction, 200.0);
      if (!hit || std::abs(hit->distance - p_lidar.norm()) > 5.0 * noise + 1e-3) ++far_off;
    }
    // 5 sigma of Gaussian noise is exceeded by 6e-7 of the points; float32 storage moves a ray by < 1e-6 rad,
    // which matters only for rays grazing an edge (a roof's, a pole's).
    EXPECT_LE(far_off, 3u) << "frame " << i << " of " << frame.cloud.points.size() << " points";
  }
}

TEST_F(SimulatedSequence, OdometryAndGroundTruthFilesAreComplete) {
  const io::Calibration calib = kitti00_calibration();
  const io::Poses odometry = io::camera_to_lidar_poses(
      io::read_kitti_poses((fs::path(*dir_) / "poses_odometry.txt").string()), calib.T_cam0_velo);
  ASSERT_EQ(odometry.size(), kFrames);
  EXPECT_TRUE(odometry.front().isApprox(Eigen::Isometry3d::Identity(), 1e-6));
  EXPECT_GT((odometry.back().translation() - loop_truth().back().translation()).norm(), 1e-4);

  std::ifstream json_file(fs::path(*dir_) / "world.json");
  const nlohmann::json world = nlohmann::json::parse(json_file);
  EXPECT_EQ(world["objects"].size(), summary_->objects);
  EXPECT_GT(summary_->objects, 10u);
  EXPECT_EQ(world["surface_samples"]["points"].get<std::size_t>(), summary_->surface_points);
  EXPECT_EQ(world["sensor"]["model"], "vlp16");

  const io::PointCloud surface = io::read_cloud((fs::path(*dir_) / "world_surface.ply").string());
  EXPECT_EQ(surface.points.size(), summary_->surface_points);
}

TEST(Simulator, SameSeedGivesIdenticalFilesOnAnyNumberOfThreads) {
  const std::string a = fresh_dir("seed_a"), b = fresh_dir("seed_b"), c = fresh_dir("seed_c");
  simulate_sequence(loop_options(a, 8, 2));
  simulate_sequence(loop_options(b, 8, 1));
  simulate_sequence(loop_options(c, 9, 2));
  for (const char* name : {"poses.txt", "poses_odometry.txt", "calib.txt", "times.txt", "world.json",
                           "world_surface.ply", "velodyne/000000.bin", "velodyne/000011.bin"}) {
    const std::string bytes = file_bytes(fs::path(a) / name);
    ASSERT_FALSE(bytes.empty()) << name;
    EXPECT_EQ(bytes, file_bytes(fs::path(b) / name)) << name;
  }
  EXPECT_NE(file_bytes(fs::path(a) / "velodyne/000000.bin"), file_bytes(fs::path(c) / "velodyne/000000.bin"));
  EXPECT_NE(file_bytes(fs::path(a) / "world.json"), file_bytes(fs::path(c) / "world.json"));
  EXPECT_NE(file_bytes(fs::path(a) / "poses_odometry.txt"), file_bytes(fs::path(c) / "poses_odometry.txt"));
  for (const auto& dir : {a, b, c}) fs::remove_all(dir);
}

TEST(Simulator, Hdl64ScansAreAsDenseAsKittis) {
  const std::string dir = fresh_dir("hdl64");
  SimulationOptions options = loop_options(dir);
  options.frames = 2;
  options.lidar = "hdl64";
  simulate_sequence(options);
  const io::KittiSequence sequence(dir);
  ASSERT_EQ(sequence.size(), 2u);
  // A real KITTI HDL-64 scan has ~120 000 points; a street of buildings returns most of the 128 000 rays.
  EXPECT_GT(sequence.read(1).cloud.points.size(), 60000u);
  fs::remove_all(dir);
}

TEST(Simulator, ReplacesTheScansOfAnEarlierLongerRun) {
  const std::string dir = fresh_dir("rerun");
  fs::create_directories(fs::path(dir) / "velodyne");
  std::ofstream(fs::path(dir) / "velodyne" / "000500.bin") << "stale";
  simulate_sequence(loop_options(dir));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "velodyne" / "000500.bin"));
  EXPECT_EQ(io::KittiSequence(dir).size(), kFrames);
  fs::remove_all(dir);
}

TEST(Simulator, MissingTrajectoryFileIsAnErrorNamingIt) {
  SimulationOptions options = loop_options(fresh_dir("missing"));
  options.trajectory_path = "/nonexistent/poses.txt";
  try {
    simulate_sequence(options);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/poses.txt"), std::string::npos) << e.what();
  }
}

/// The message of what simulate_sequence throws, or "" when it succeeds.
std::string refusal(const SimulationOptions& options) {
  try {
    simulate_sequence(options);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Simulator, OptionsOutOfRangeAreRefusedBeforeAnythingIsWritten) {
  const std::string dir = fresh_dir("ranges");
  const std::vector<std::pair<std::function<void(SimulationOptions&)>, std::string>> cases = {
      {[](SimulationOptions& o) { o.frames = 0; }, "--frames is 0; expected 1 to 100000"},
      {[](SimulationOptions& o) { o.frames = kMaxFrames + 1; }, "--frames is 100001"},
      {[](SimulationOptions& o) { o.first = std::numeric_limits<std::size_t>::max(); }, "--first is"},
      {[](SimulationOptions& o) { o.threads = 100000; }, "--threads is 100000; expected 0 to 256"},
      {[](SimulationOptions& o) { o.surface_spacing = std::nan(""); }, "--surface-spacing is nan m"},
      {[](SimulationOptions& o) { o.surface_spacing = 0.0; }, "expected 0.05 to 10 m"},
      {[](SimulationOptions& o) { o.out_dir = ""; }, "--out"},
  };
  for (const auto& [change, said] : cases) {
    SimulationOptions options = loop_options(dir);
    change(options);
    const std::string message = refusal(options);
    EXPECT_NE(message.find(said), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(dir)) << said;
  }
}

TEST(Simulator, ATrajectoryTheRunWouldOverwriteIsRefused) {
  const std::string dir = fresh_dir("overwrite");
  fs::create_directories(dir);
  const std::string text = "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n";
  for (const char* name : {"poses.txt", "poses_odometry.txt", "times.txt"}) {
    std::ofstream(fs::path(dir) / name) << text;
    SimulationOptions options = loop_options(dir);
    options.frames = 2;
    options.first = 0;
    options.trajectory_path = (fs::path(dir) / "." / name).string();
    const std::string message = refusal(options);
    EXPECT_NE(message.find("--trajectory"), std::string::npos) << message;
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_EQ(file_bytes(fs::path(dir) / name), text);
  }
  EXPECT_FALSE(fs::exists(fs::path(dir) / "velodyne")) << "nothing was written";
  SimulationOptions options = loop_options(dir);
  options.trajectory_path = dir;
  EXPECT_NE(refusal(options).find("is a directory"), std::string::npos) << refusal(options);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace topomap::simulate
