// Single point clouds: KITTI .bin, .xyz, .pcd, .ply, and the errors each reader gives.
#include "io/cloud_file.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "io/error.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::io {
namespace {

using testing::TempDir;

std::string error_of(const std::function<void()>& f) {
  return testing::error_of<IoError>(f);
}

TEST(KittiBin, RoundTripKeepsPointsAndIntensity) {
  TempDir dir;
  PointCloud cloud;
  cloud.points = {{1.5, -2.25, 0.0}, {0.0, 0.0, -3.0}, {100.0, 50.0, 2.0}};
  cloud.intensity = {0.1f, 0.5f, 1.0f};
  write_kitti_bin(dir.file("a.bin"), cloud);
  const PointCloud back = read_kitti_bin(dir.file("a.bin"));
  ASSERT_EQ(back.points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR((back.points[i] - cloud.points[i]).norm(), 0.0, 1e-5);
    EXPECT_FLOAT_EQ(back.intensity[i], cloud.intensity[i]);
  }
  EXPECT_EQ(back.dropped_nonfinite, 0u);
}

TEST(KittiBin, SizeNotMultipleOf16NamesFileAndByteOffset) {
  TempDir dir;
  const std::string path = dir.write("bad.bin", std::string(16 * 2 + 7, '\0'));
  const std::string message = error_of([&] { read_kitti_bin(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("byte 32"), std::string::npos) << message;
  EXPECT_NE(message.find("multiple of 16"), std::string::npos) << message;
}

TEST(KittiBin, NonFinitePointsAreDroppedAndCounted) {
  TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float raw[] = {1, 2, 3, 0, nan, 0, 0, 0, 0, inf, 0, 0, 4, 5, 6, 0};
  const std::string path = dir.write("nan.bin", std::string(reinterpret_cast<const char*>(raw), sizeof(raw)));
  const PointCloud cloud = read_kitti_bin(path);
  EXPECT_EQ(cloud.points.size(), 2u);
  EXPECT_EQ(cloud.dropped_nonfinite, 2u);
  EXPECT_EQ(cloud.points[1], Eigen::Vector3d(4, 5, 6));
}

TEST(KittiBin, FilesLargerThanAnyScanAreRefusedBeforeAllocating) {
  TempDir dir;
  // Sparse files: no disk space used, but a reader that trusted the size would allocate all of it.
  for (const std::uint64_t size :
       {(std::uint64_t{256} << 20) + 16, std::uint64_t{16} << 30, std::uint64_t{1} << 40}) {
    const std::string path = dir.file("000000.bin");
    { std::ofstream(path, std::ios::binary); }
    std::filesystem::resize_file(path, size);
    const auto start = std::chrono::steady_clock::now();
    const std::string message = error_of([&] { read_kitti_bin(path); });
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    EXPECT_NE(
        message.find(path + ": file size " + std::to_string(size) + " bytes is more than any lidar scan"),
        std::string::npos)
        << message;
  }
  // A size within the bound still reads (a sparse file reads as zeros: 1000 points at the origin).
  const std::string path = dir.file("000001.bin");
  { std::ofstream(path, std::ios::binary); }
  std::filesystem::resize_file(path, 16 * 1000);
  EXPECT_EQ(read_kitti_bin(path).points.size(), 1000u);
}

TEST(KittiBin, DirectoriesAndFifosNamedLikeScansAreRefusedByKind) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "000003.bin");
  const std::string message = error_of([&] { read_kitti_bin(dir.file("000003.bin")); });
  EXPECT_NE(message.find(dir.file("000003.bin")), std::string::npos) << message;
  EXPECT_NE(message.find("directory"), std::string::npos) << message;
  EXPECT_EQ(message.find("9223372036854775807"), std::string::npos) << message;
  ASSERT_EQ(::mkfifo(dir.file("000004.bin").c_str(), 0600), 0);
  EXPECT_NE(error_of([&] { read_kitti_bin(dir.file("000004.bin")); }).find("FIFO"), std::string::npos);
}

TEST(MissingFile, EveryReaderNamesIt) {
  for (const std::string path : {"/nonexistent/a.xyz", "/nonexistent/a.pcd", "/nonexistent/a.ply"}) {
    EXPECT_NE(error_of([&] { read_cloud(path); }).find(path), std::string::npos) << path;
  }
}

TEST(KittiBin, MissingFileIsAnErrorNamingIt) {
  const std::string message = error_of([] { read_kitti_bin("/nonexistent/000000.bin"); });
  EXPECT_NE(message.find("/nonexistent/000000.bin"), std::string::npos) << message;
}

TEST(Xyz, ReadsCommentsBlankLinesAndExtraColumns) {
  TempDir dir;
  const std::string path = dir.write("a.xyz", "# header\n1 2 3\n\n-4.5 0 1e-3 7\n  0 0 0\n");
  const PointCloud cloud = read_xyz(path);
  ASSERT_EQ(cloud.points.size(), 3u);
  EXPECT_EQ(cloud.points[1], Eigen::Vector3d(-4.5, 0, 1e-3));
}

TEST(Xyz, BadLineNamesFileAndLine) {
  TempDir dir;
  const std::string path = dir.write("bad.xyz", "1 2 3\n4 5\n");
  EXPECT_NE(error_of([&] { read_xyz(path); }).find(path + ":2:"), std::string::npos);
  const std::string path2 = dir.write("bad2.xyz", "1 2 3\n1 2 3\n1 x 3\n");
  const std::string message = error_of([&] { read_xyz(path2); });
  EXPECT_NE(message.find(path2 + ":3:"), std::string::npos) << message;
  EXPECT_NE(message.find("'x'"), std::string::npos) << message;
}

TEST(Xyz, NonFiniteDroppedAndCounted) {
  TempDir dir;
  const PointCloud cloud = read_xyz(dir.write("n.xyz", "1 2 3\nnan 0 0\n0 inf 0\n"));
  EXPECT_EQ(cloud.points.size(), 1u);
  EXPECT_EQ(cloud.dropped_nonfinite, 2u);
  // Every spelling from_chars takes, with and without intensity, and a line of three NaNs.
  const PointCloud more = read_cloud(
      dir.write("m.txt", "NaN 0 0 1\n0 -nan 0 1\n0 0 +inf 1\n-Infinity 0 0 1\nnan nan nan 1\n7 8 9 1\n"));
  ASSERT_EQ(more.points.size(), 1u);
  EXPECT_EQ(more.dropped_nonfinite, 5u);
  EXPECT_EQ(more.intensity.size(), 1u);
}

TEST(Pcl, ReadsAsciiPcdWithIntensity) {
  TempDir dir;
  const std::string path = dir.write("a.pcd",
                                     "VERSION .7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
                                     "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n"
                                     "DATA ascii\n1 2 3 0.5\nnan nan nan 0\n-1 0 2.5 1\n");
  const PointCloud cloud = read_cloud(path);
  ASSERT_EQ(cloud.points.size(), 2u);
  EXPECT_EQ(cloud.dropped_nonfinite, 1u);
  EXPECT_NEAR((cloud.points[1] - Eigen::Vector3d(-1, 0, 2.5)).norm(), 0.0, 1e-6);
  ASSERT_EQ(cloud.intensity.size(), 2u);
  EXPECT_FLOAT_EQ(cloud.intensity[0], 0.5f);
}

TEST(Pcl, ReadsAsciiPly) {
  TempDir dir;
  const std::string path = dir.write("a.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n1 2 3\n4 5 6\n");
  const PointCloud cloud = read_cloud(path);
  ASSERT_EQ(cloud.points.size(), 2u);
  EXPECT_NEAR((cloud.points[1] - Eigen::Vector3d(4, 5, 6)).norm(), 0.0, 1e-6);
}

TEST(Pcl, GarbageIsAnErrorNotACrash) {
  TempDir dir;
  const std::string path = dir.write("g.pcd", "this is not a point cloud\n");
  EXPECT_NE(error_of([&] { read_cloud(path); }).find(path), std::string::npos);
}

TEST(ReadCloud, UnknownExtensionIsAnError) {
  TempDir dir;
  const std::string path = dir.write("a.las", "x");
  EXPECT_NE(error_of([&] { read_cloud(path); }).find("unknown point cloud extension"), std::string::npos);
}

TEST(RealData, SixKittiScansAreFiniteAndFull) {
  TOPOMAP_REQUIRE_SHARED(dir, "data/kitti/scans_6frames/velodyne");
  for (int i = 0; i < 6; ++i) {
    const PointCloud cloud = read_kitti_bin(dir + "/00000" + std::to_string(i) + ".bin");
    EXPECT_GT(cloud.points.size(), 100000u) << "scan " << i;
    EXPECT_LT(cloud.points.size(), 140000u) << "scan " << i;
    EXPECT_EQ(cloud.intensity.size(), cloud.points.size());
    for (const auto& p : cloud.points) ASSERT_TRUE(p.allFinite());
    double max_range = 0.0;
    for (const auto& p : cloud.points) max_range = std::max(max_range, p.norm());
    EXPECT_GT(max_range, 20.0);
    EXPECT_LT(max_range, 150.0);
  }
}

TEST(RealData, BenchmarkSceneXyz) {
  TOPOMAP_REQUIRE_SHARED(path, "bench/polytope/sphere.xyz");
  EXPECT_EQ(read_cloud(path).points.size(), 3600u);
}

}  // namespace
}  // namespace topomap::io
