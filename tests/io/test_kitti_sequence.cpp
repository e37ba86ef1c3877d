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

/// Removes scans, leaving a numbering with gaps.
void remove_scans(const TempDir& dir, std::initializer_list<std::size_t> numbers) {
  for (std::size_t n : numbers) std::filesystem::remove(scan_path(dir.path().string(), n));
}

TEST(KittiNumbering, GapsArePairedByNumberNeverByPosition) {
  TempDir dir;
  make_sequence(dir, 5, 5, false, true);  // pose i: 1 m along z per frame; time 5 + 0.1 i
  remove_scans(dir, {1, 3});
  const KittiSequence seq(dir.path().string());
  ASSERT_EQ(seq.size(), 3u);
  ASSERT_EQ(seq.notes().size(), 2u);  // the gap, and no calib.txt
  EXPECT_NE(seq.notes()[0].find("has no 000001.bin"), std::string::npos) << seq.notes()[0];
  const std::size_t numbers[] = {0, 2, 4};
  for (std::size_t i = 0; i < 3; ++i) {
    const Frame f = seq.read(i);
    EXPECT_EQ(f.index, numbers[i]);
    EXPECT_EQ(seq.scan_number(i), numbers[i]);
    EXPECT_NEAR(f.time, 5.0 + 0.1 * static_cast<double>(numbers[i]), 1e-9);
    EXPECT_TRUE(
        f.T_world_lidar->translation().isApprox(Eigen::Vector3d(0, 0, static_cast<double>(numbers[i]))));
    EXPECT_EQ(f.cloud.points.size(), numbers[i] + 1);  // scan n holds n + 1 points
    EXPECT_TRUE(seq.lidar_poses()[i].isApprox(*f.T_world_lidar));
  }
  // Without times.txt the 10 Hz clock follows the number too.
  std::filesystem::remove(dir.file("times.txt"));
  EXPECT_NEAR(KittiSequence(dir.path().string()).read(2).time, 0.4, 1e-12);
}

TEST(KittiNumbering, AFileTooShortForTheLastScanNumberIsAnError) {
  TempDir dir;
  make_sequence(dir, 5, 4, true, true);  // 5 scans, 4 poses: scan 4 has no pose
  remove_scans(dir, {1});                // 4 scans and 4 poses: counts agree, numbers do not
  const std::string message = error_of([&] { KittiSequence seq(dir.path().string()); });
  EXPECT_NE(message.find("poses.txt: has 4 poses but velodyne/ has scan 000004.bin, which is entry 5"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("fewer poses than scans"), std::string::npos) << message;
  // times.txt too: 6 timestamps for scans 0..4 is one too many.
  make_sequence(dir, 5, 5, true, false);
  remove_scans(dir, {1});
  dir.write("times.txt", "0\n0.1\n0.2\n0.3\n0.4\n0.5\n");
  EXPECT_NE(error_of([&] {
              KittiSequence seq(dir.path().string());
            }).find("times.txt: has 6 timestamps but the last scan in velodyne/ is 000004.bin, entry 5"),
            std::string::npos);
}

TEST(KittiNumbering, TwoNamesOfOneNumberAreAnError) {
  TempDir dir;
  make_sequence(dir, 3, 3, true, true);
  std::filesystem::copy_file(scan_path(dir.path().string(), 1), dir.file("velodyne/1.bin"));
  const std::string message = error_of([&] { KittiSequence seq(dir.path().string()); });
  EXPECT_NE(message.find("velodyne"), std::string::npos) << message;
  EXPECT_NE(message.find("are both scan 1"), std::string::npos) << message;
  EXPECT_NE(message.find("000001.bin"), std::string::npos) << message;
  EXPECT_NE(message.find(" 1.bin"), std::string::npos) << message;
}

TEST(KittiNumbering, ANumberBeyond64BitsIsAnErrorNamingTheFile) {
  TempDir dir;
  make_sequence(dir, 2, 2, true, true);
  const std::string big = dir.write("velodyne/99999999999999999999999.bin", std::string(16, '\0'));
  const std::string message = error_of([&] { KittiSequence seq(dir.path().string()); });
  EXPECT_NE(message.find(big + ": scan number 99999999999999999999999 is larger than"), std::string::npos)
      << message;
}

TEST(KittiNumbering, FoldersNamedLikeScansOrTextFilesAreRefusedAtOpening) {
  TempDir dir;
  make_sequence(dir, 3, 3, true, true);
  std::filesystem::create_directories(dir.path() / "velodyne" / "000003.bin");
  std::string message = error_of([&] { KittiSequence seq(dir.path().string()); });
  EXPECT_NE(message.find("000003.bin"), std::string::npos) << message;
  EXPECT_NE(message.find("directory"), std::string::npos) << message;
  std::filesystem::remove(dir.path() / "velodyne" / "000003.bin");
  for (const char* name : {"poses.txt", "calib.txt", "times.txt"}) {
    const std::filesystem::path file = dir.path() / name;
    const std::filesystem::path aside = dir.path() / (std::string(name) + ".aside");
    std::filesystem::rename(file, aside);
    std::filesystem::create_directories(file);
    message = error_of([&] { KittiSequence seq(dir.path().string()); });
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("directory"), std::string::npos) << message;
    std::filesystem::remove(file);
    std::filesystem::rename(aside, file);
  }
  EXPECT_EQ(KittiSequence(dir.path().string()).size(), 3u);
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
