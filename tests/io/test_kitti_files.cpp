// KITTI poses, calibration and timestamps; the camera <-> lidar pose conversion.
#include "io/kitti_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "io/error.hpp"
#include "io/trajectory_file.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::io {
namespace {

using testing::TempDir;

std::string error_of(const std::function<void()>& f) {
  return testing::error_of<IoError>(f);
}

constexpr const char* kIdentityLine = "1 0 0 0 0 1 0 0 0 0 1 0\n";

TEST(Poses, RoundTrip) {
  TempDir dir;
  Poses poses;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 5; ++i) {
    T.rotate(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(0.2, 1.0, 0.3).normalized()));
    T.translation() += Eigen::Vector3d(1.0, -0.5 * i, 0.25);
    poses.push_back(T);
  }
  write_kitti_poses(dir.file("p.txt"), poses);
  const Poses back = read_kitti_poses(dir.file("p.txt"));
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) EXPECT_TRUE(back[i].isApprox(poses[i], 1e-10));
}

TEST(Poses, LineWithoutTwelveNumbersNamesFileAndLine) {
  TempDir dir;
  const std::string path =
      dir.write("p.txt", std::string(kIdentityLine) + kIdentityLine + "1 0 0 0 0 1 0 0 0 0 1\n");
  const std::string message = error_of([&] { read_kitti_poses(path); });
  EXPECT_NE(message.find(path + ":3:"), std::string::npos) << message;
  EXPECT_NE(message.find("expected 12 numbers, found 11"), std::string::npos) << message;
}

TEST(Poses, NonFiniteAndNonRotationAreErrors) {
  TempDir dir;
  const std::string nan_path = dir.write("n.txt", "1 0 0 nan 0 1 0 0 0 0 1 0\n");
  EXPECT_NE(error_of([&] { read_kitti_poses(nan_path); }).find(":1:"), std::string::npos);
  const std::string scaled = dir.write("s.txt", "2 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_NE(error_of([&] { read_kitti_poses(scaled); }).find("not a rotation"), std::string::npos);
}

TEST(Poses, AbsurdTranslationsAreRefusedAtTheLine) {
  TempDir dir;
  for (const std::string t : {"1e30", "-1e8", "1.0000001e7", "1e308"}) {
    const std::string path =
        dir.write("far.txt", std::string(kIdentityLine) + "1 0 0 " + t + " 0 1 0 0 0 0 1 0\n");
    const std::string message = error_of([&] { read_kitti_poses(path); });
    EXPECT_NE(message.find(path + ":2: translation of "), std::string::npos) << message;
    EXPECT_NE(message.find("expected at most 10000000 m"), std::string::npos) << message;
    EXPECT_EQ(message.find(" inf m"), std::string::npos) << message;
  }
  // Within the bound: 9,000 km is still a pose.
  EXPECT_EQ(read_kitti_poses(dir.write("ok.txt", "1 0 0 9e6 0 1 0 0 0 0 1 -1e6\n")).size(), 1u);
}

TEST(Tum, RoundTripAndAbsurdTranslationsRefusedAtTheLine) {
  TempDir dir;
  Poses poses(2, Eigen::Isometry3d::Identity());
  poses[1].translation() = Eigen::Vector3d(3.0, -1.0, 0.5);
  write_tum_trajectory(dir.file("t.txt"), {0.0, 0.1}, poses);
  std::vector<double> times;
  const Poses back = read_tum_trajectory(dir.file("t.txt"), &times);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[1].isApprox(poses[1], 1e-9));
  const std::string path = dir.write("far.txt", "0 0 0 0 0 0 0 1\n0.1 1e30 0 0 0 0 0 1\n");
  const std::string message = error_of([&] { read_tum_trajectory(path); });
  EXPECT_NE(message.find(path + ":2: translation of 1e+30 m: expected at most 10000000 m"), std::string::npos)
      << message;
}

TEST(Poses, AReflectionIsRefusedSayingItsDeterminant) {
  TempDir dir;
  // Orthonormal, |R^T R - I| = 0, but det = -1: a mirror, not a rotation.
  for (const std::string line : {"-1 0 0 0 0 1 0 0 0 0 1 0", "0 1 0 0 1 0 0 0 0 0 1 0"}) {
    const std::string path = dir.write("mirror.txt", line + "\n");
    const std::string message = error_of([&] { read_kitti_poses(path); });
    EXPECT_NE(message.find(path + ":1: the 3x3 block is not a rotation"), std::string::npos) << message;
    EXPECT_NE(message.find("det R = -1.000000"), std::string::npos) << message;
    EXPECT_NE(message.find("reflection"), std::string::npos) << message;
  }
}

TEST(Calib, ASecondTrOrPLineIsAnErrorNamingBothLines) {
  TempDir dir;
  const std::string tr = "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n";
  const std::string p0 = "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n";
  for (const std::string& text : {p0 + tr + "Tr: 1 0 0 5 0 1 0 0 0 0 1 0\n",
                                  p0 + tr + "Tr_velo_to_cam: 1 0 0 5 0 1 0 0 0 0 1 0\n", p0 + tr + p0}) {
    const std::string path = dir.write("calib.txt", text);
    const std::string message = error_of([&] { read_kitti_calib(path); });
    EXPECT_NE(message.find(path + ":3: a second '"), std::string::npos) << message;
    EXPECT_NE(message.find("(the first is line "), std::string::npos) << message;
  }
  const std::string far = dir.write("far.txt", "Tr: 1 0 0 1e30 0 1 0 0 0 0 1 0\n");
  EXPECT_NE(error_of([&] { read_kitti_calib(far); }).find(far + ":1: translation of 1e+30 m"),
            std::string::npos);
}

TEST(TextFiles, AFolderInPlaceOfAFileIsRefusedByKind) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "poses.txt");
  std::filesystem::create_directories(dir.path() / "calib.txt");
  std::filesystem::create_directories(dir.path() / "times.txt");
  for (const auto& read : std::vector<std::function<void()>>{
           [&] { read_kitti_poses(dir.file("poses.txt")); }, [&] { read_kitti_calib(dir.file("calib.txt")); },
           [&] { read_kitti_times(dir.file("times.txt")); }}) {
    const std::string message = error_of(read);
    EXPECT_NE(message.find(dir.path().string()), std::string::npos) << message;
    EXPECT_NE(message.find("directory"), std::string::npos) << message;
  }
}

TEST(Calib, MissingTrIsAnError) {
  TempDir dir;
  const std::string path = dir.write("calib.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_NE(error_of([&] { read_kitti_calib(path); }).find("no 'Tr:'"), std::string::npos);
}

TEST(Calib, RoundTrip) {
  TempDir dir;
  Calibration calib;
  for (int i = 0; i < 4; ++i) calib.P[i].setConstant(i + 0.5);
  calib.T_cam0_velo.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  calib.T_cam0_velo.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  write_kitti_calib(dir.file("calib.txt"), calib);
  const Calibration back = read_kitti_calib(dir.file("calib.txt"));
  EXPECT_TRUE(back.T_cam0_velo.isApprox(calib.T_cam0_velo, 1e-10));
  EXPECT_TRUE(back.P[3].isApprox(calib.P[3]));
}

TEST(Times, DecreasingAndMalformedAreErrors) {
  TempDir dir;
  EXPECT_NE(error_of([&] { read_kitti_times(dir.write("t.txt", "0\n0.1\n0.05\n")); }).find(":3:"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_kitti_times(dir.write("u.txt", "0\n0.1 0.2\n")); }).find(":2:"),
            std::string::npos);
  EXPECT_EQ(read_kitti_times(dir.write("ok.txt", "0\n1.5e-1\n")).size(), 2u);
}

TEST(Conversion, CameraToLidarAndBack) {
  Eigen::Isometry3d Tr = Eigen::Isometry3d::Identity();
  Tr.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;  // lidar x forward -> camera z forward
  Tr.translation() = Eigen::Vector3d(0.0, -0.08, -0.27);
  Eigen::Isometry3d T_cam = Eigen::Isometry3d::Identity();
  T_cam.translation() = Eigen::Vector3d(0.0, 0.0, 2.0);  // 2 m forward along the camera's z
  const Poses lidar = camera_to_lidar_poses({T_cam}, Tr);
  // By hand: a pure translation t in camera frame is R_tr^T t in the lidar frame: 2 m along lidar x.
  EXPECT_TRUE(lidar[0].translation().isApprox(Eigen::Vector3d(2.0, 0.0, 0.0), 1e-12));
  EXPECT_TRUE(lidar[0].linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(lidar_to_camera_poses(lidar, Tr)[0].isApprox(T_cam, 1e-12));
}

TEST(RealData, Kitti00PosesAndCalib) {
  TOPOMAP_REQUIRE_SHARED(poses_path, "data/kitti/poses/00.txt");
  TOPOMAP_REQUIRE_SHARED(calib_path, "data/kitti/poses/calib_00.txt");
  TOPOMAP_REQUIRE_SHARED(times_path, "data/kitti/poses/times_00.txt");
  const Poses cam = read_kitti_poses(poses_path);
  ASSERT_EQ(cam.size(), 4541u);
  for (const auto& T : cam) ASSERT_TRUE(T.matrix().allFinite());
  EXPECT_EQ(read_kitti_times(times_path).size(), 4541u);
  const Calibration calib = read_kitti_calib(calib_path);
  // Tr's first row in calib_00.txt: 4.276802e-04 -9.999672e-01 -8.084491e-03 -1.198459e-02
  EXPECT_NEAR(calib.T_cam0_velo.translation().x(), -1.198459e-02, 1e-6);
  EXPECT_NEAR(calib.T_cam0_velo.linear()(0, 1), -9.999672e-01, 1e-5);
  const Poses lidar = camera_to_lidar_poses(cam, calib.T_cam0_velo);
  // Frame 1 moves t_cam = (-0.0469, -0.0284, 0.8587) m. Camera z is lidar x, camera x is -lidar y and
  // camera y is -lidar z, so by hand the lidar moved about (0.8587, 0.0469, 0.0284) m; the Tr offset and
  // the small rotation change that by under a centimetre.
  EXPECT_NEAR(lidar[1].translation().x(), 0.8587, 0.01);
  EXPECT_NEAR(lidar[1].translation().y(), 0.0469, 0.01);
  EXPECT_NEAR(lidar[1].translation().z(), 0.0284, 0.01);
  EXPECT_TRUE(lidar[0].isApprox(Eigen::Isometry3d::Identity(), 1e-6));
  // Frames 1559-1641 are the first revisit of sequence 00: they pass within 5 m of frame 113.
  double closest = 1e9;
  for (std::size_t i = 1559; i <= 1641; ++i) {
    closest = std::min(closest, (lidar[113].translation() - lidar[i].translation()).norm());
  }
  EXPECT_LT(closest, 5.0);
  const Poses back = lidar_to_camera_poses(lidar, calib.T_cam0_velo);
  for (std::size_t i = 0; i < cam.size(); i += 97) EXPECT_TRUE(back[i].isApprox(cam[i], 1e-9));
}

}  // namespace
}  // namespace topomap::io
