// Opening and streaming a KITTI sequence folder; inconsistent folders give errors that name the file.
#include "io/kitti_sequence.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::io {
namespace {

using testing::TempDir;

std::string error_of(const std::function<void()>& f) {
  return testing::error_of<IoError>(f);
}

/// A sequence of `scans` frames, each a cloud of i + 1 points, moving 1 m along camera z per frame.
void make_sequence(const TempDir& dir, std::size_t scans, std::size_t poses, bool with_calib,
                   bool with_times) {
  std::filesystem::create_directories(dir.path() / "velodyne");
  for (std::size_t i = 0; i < scans; ++i) {
    PointCloud cloud;
    for (std::size_t k = 0; k <= i; ++k) cloud.points.emplace_back(1.0 + k, 2.0, -1.0);
    write_kitti_bin(scan_path(dir.path().string(), i), cloud);
  }
  Poses T_cam;
  for (std::size_t i = 0; i < poses; ++i) {
    T_cam.push_back(Eigen::Isometry3d::Identity());
    T_cam.back().translation() = Eigen::Vector3d(0, 0, static_cast<double>(i));
  }
  write_kitti_poses(dir.file("poses.txt"), T_cam);
  if (with_calib) {
    Calibration calib;
    for (auto& P : calib.P) P.setZero();
    calib.T_cam0_velo.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
    write_kitti_calib(dir.file("calib.txt"), calib);
  }
  if (with_times) {
    std::vector<double> times;
    for (std::size_t i = 0; i < scans; ++i) times.push_back(0.1 * static_cast<double>(i) + 5.0);
    write_kitti_times(dir.file("times.txt"), times);
  }
}

TEST(KittiSequence, StreamsFramesWithLidarPoses) {
  TempDir dir;
  make_sequence(dir, 3, 3, true, true);
  const KittiSequence seq(dir.path().string());
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_TRUE(seq.has_poses());
  EXPECT_TRUE(seq.notes().empty());
  const Frame f = seq.read(2);
  EXPECT_EQ(f.index, 2u);
  EXPECT_NEAR(f.time, 5.2, 1e-9);
  EXPECT_EQ(f.cloud.points.size(), 3u);
  ASSERT_TRUE(f.T_world_lidar.has_value());
  EXPECT_TRUE(f.T_world_lidar->translation().isApprox(Eigen::Vector3d(2, 0, 0), 1e-9));  // camera z = lidar x
}

TEST(KittiSequence, MorePosesThanScansIsAnError) {
  TempDir dir;
  make_sequence(dir, 3, 4, true, true);
  const std::string message = error_of([&] { KittiSequence seq(dir.path().string()); });
  EXPECT_NE(message.find("poses.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("more poses than scans"), std::string::npos) << message;
}

TEST(KittiSequence, FewerPosesThanScansIsAnError) {
  TempDir dir;
  make_sequence(dir, 3, 2, true, true);
  EXPECT_NE(error_of([&] { KittiSequence seq(dir.path().string()); }).find("fewer poses than scans"),
            std::string::npos);
}

TEST(KittiSequence, WithoutCalibAndTimesSaysSoAndAssumes10Hz) {
  TempDir dir;
  make_sequence(dir, 2, 2, false, false);
  const KittiSequence seq(dir.path().string());
  ASSERT_EQ(seq.notes().size(), 2u);
  EXPECT_NEAR(seq.read(1).time, 0.1, 1e-12);
  EXPECT_TRUE(seq.read(1).T_world_lidar->translation().isApprox(Eigen::Vector3d(0, 0, 1)));
}

TEST(KittiSequence, MissingFolderAndMissingVelodyneAreErrors) {
  EXPECT_NE(error_of([] { KittiSequence seq("/nonexistent/seq"); }).find("/nonexistent/seq"),
            std::string::npos);
  TempDir dir;
  EXPECT_NE(error_of([&] { KittiSequence seq(dir.path().string()); }).find("velodyne"), std::string::npos);
}

TEST(KittiSequence, BadPoseLineNamesTheLine) {
  TempDir dir;
  make_sequence(dir, 2, 2, true, true);
  dir.write("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_NE(error_of([&] { KittiSequence seq(dir.path().string()); }).find("poses.txt:2:"),
            std::string::npos);
}

TEST(KittiSequence, RealScansWithoutPoses) {
  TOPOMAP_REQUIRE_SHARED(dir, "data/kitti/scans_6frames");
  const KittiSequence seq(dir);
  EXPECT_EQ(seq.size(), 6u);
  EXPECT_FALSE(seq.has_poses());
  const Frame f = seq.read(5);
  EXPECT_EQ(f.index, 5u);
  EXPECT_GT(f.cloud.points.size(), 100000u);
}

}  // namespace
}  // namespace topomap::io
