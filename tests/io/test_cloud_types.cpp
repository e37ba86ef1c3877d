// PLY and PCD files of every scalar type, ascii and binary, written by hand: each must read back the
// values it holds (a type PCL's PointXYZ conversion skipped used to read as zeros).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::io {
namespace {

using testing::TempDir;

/// The three points every file holds: small whole numbers, so that every type (int8 to double) holds them
/// exactly, and the second has one negative coordinate for the signed types.
const std::vector<Eigen::Vector3d> kPoints = {{1, 2, 3}, {100, 50, 7}, {0, 9, 120}};
const std::vector<Eigen::Vector3d> kSignedPoints = {{1, 2, 3}, {-100, 50, -7}, {0, -9, 120}};

template <typename T>
std::string bytes_of(double value, bool big_endian) {
  const T v = static_cast<T>(value);
  std::string s(sizeof v, '\0');
  std::memcpy(s.data(), &v, sizeof v);
  if (big_endian) std::reverse(s.begin(), s.end());
  return s;
}

/// `value` encoded as PLY/PCD type `type` (PLY names; sizes and signedness as the PLY spec says).
std::string encode(const std::string& type, double value, bool big_endian) {
  if (type == "char" || type == "int8") return bytes_of<std::int8_t>(value, big_endian);
  if (type == "uchar" || type == "uint8") return bytes_of<std::uint8_t>(value, big_endian);
  if (type == "short" || type == "int16") return bytes_of<std::int16_t>(value, big_endian);
  if (type == "ushort" || type == "uint16") return bytes_of<std::uint16_t>(value, big_endian);
  if (type == "int" || type == "int32") return bytes_of<std::int32_t>(value, big_endian);
  if (type == "uint" || type == "uint32") return bytes_of<std::uint32_t>(value, big_endian);
  if (type == "int64") return bytes_of<std::int64_t>(value, big_endian);
  if (type == "uint64") return bytes_of<std::uint64_t>(value, big_endian);
  if (type == "float" || type == "float32") return bytes_of<float>(value, big_endian);
  return bytes_of<double>(value, big_endian);
}

bool is_signed(const std::string& type) {
  return type[0] != 'u';
}

void expect_points(const PointCloud& cloud, const std::vector<Eigen::Vector3d>& expected,
                   const std::string& what) {
  ASSERT_EQ(cloud.points.size(), expected.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(cloud.points[i], expected[i]) << what << ", point " << i;
  EXPECT_EQ(cloud.dropped_nonfinite, 0u) << what;
}

const char* const kPlyTypes[] = {"char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
                                 "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};

std::string ply_header(const std::string& format, const std::string& type, std::size_t n) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(n) + "\nproperty " + type +
         " x\nproperty " + type + " y\nproperty " + type + " z\nend_header\n";
}

TEST(PlyTypes, EveryScalarTypeReadsItsValuesInAsciiAndBothBinaryOrders) {
  TempDir dir;
  for (const std::string type : kPlyTypes) {
    const auto& points = is_signed(type) ? kSignedPoints : kPoints;
    std::string ascii = ply_header("ascii", type, points.size());
    std::string little = ply_header("binary_little_endian", type, points.size());
    std::string big = ply_header("binary_big_endian", type, points.size());
    for (const auto& p : points) {
      for (int a = 0; a < 3; ++a) {
        ascii += std::to_string(static_cast<long>(p[a])) + (a == 2 ? "\n" : " ");
        little += encode(type, p[a], false);
        big += encode(type, p[a], true);
      }
    }
    expect_points(read_cloud(dir.write(type + "_ascii.ply", ascii)), points, type + " ascii");
    expect_points(read_cloud(dir.write(type + "_le.ply", little)), points, type + " binary little endian");
    expect_points(read_cloud(dir.write(type + "_be.ply", big)), points, type + " binary big endian");
  }
}

TEST(PlyTypes, DoubleKeepsItsPrecisionAndIntensityIsRead) {
  TempDir dir;
  std::string text =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
      "property double z\nproperty uchar intensity\nend_header\n";
  text += encode("double", 123456.789012345, false) + encode("double", -0.000123456789, false) +
          encode("double", 4.0e6, false) + encode("uchar", 200, false);
  const PointCloud cloud = read_cloud(dir.write("precise.ply", text));
  ASSERT_EQ(cloud.points.size(), 1u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3d(123456.789012345, -0.000123456789, 4.0e6));
  ASSERT_EQ(cloud.intensity.size(), 1u);
  EXPECT_EQ(cloud.intensity[0], 200.0f);
}

/// The header mapping/export/map_export.cpp writes for `topomap export --ply`: double x y z, uchar colours,
/// then triangle and trajectory-edge elements that the cloud reader must step over.
TEST(PlyTypes, ReadsTheFileTopomapExportWrites) {
  TempDir dir;
  const std::string text =
      "ply\nformat ascii 1.0\ncomment topomap map: polytopes (one colour each) and keyframe trajectory, "
      "odometry poses, world frame, metres\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 2\n"
      "property list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
      "end_header\n"
      "12.345678 -3.250000 1.500000 255 0 0\n0.000000 0.000000 0.000000 255 0 0\n"
      "1.000000 2.000000 3.000000 255 0 0\n-7.125000 4.000000 0.062500 0 255 0\n"
      "3 0 1 2\n3 1 2 3\n2 3\n";
  const PointCloud cloud = read_cloud(dir.write("map.ply", text));
  expect_points(cloud, {{12.345678, -3.25, 1.5}, {0, 0, 0}, {1, 2, 3}, {-7.125, 4, 0.0625}}, "export --ply");
}

/// PCD TYPE and SIZE for each C type, as PCL writes them.
struct PcdType {
  const char* type;
  int size;
  const char* ply_name;  // the encode() name of the same C type
};
const PcdType kPcdTypes[] = {{"F", 4, "float32"}, {"F", 8, "float64"}, {"I", 1, "int8"},  {"I", 2, "int16"},
                             {"I", 4, "int32"},   {"I", 8, "int64"},   {"U", 1, "uint8"}, {"U", 2, "uint16"},
                             {"U", 4, "uint32"},  {"U", 8, "uint64"}};

std::string pcd_header(const PcdType& t, std::size_t n, const std::string& data) {
  const std::string size = std::to_string(t.size);
  return std::string("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE ") + size + " " + size + " " + size +
         "\nTYPE " + t.type + " " + t.type + " " + t.type + "\nCOUNT 1 1 1\nWIDTH " + std::to_string(n) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA " + data + "\n";
}

TEST(PcdTypes, EveryTypeAndSizeReadsItsValuesInAsciiAndBinary) {
  TempDir dir;
  for (const PcdType& t : kPcdTypes) {
    const auto& points = t.type[0] == 'U' ? kPoints : kSignedPoints;
    const std::string name = std::string(t.type) + std::to_string(t.size);
    std::string ascii = pcd_header(t, points.size(), "ascii");
    std::string binary = pcd_header(t, points.size(), "binary");
    for (const auto& p : points) {
      for (int a = 0; a < 3; ++a) {
        ascii += std::to_string(static_cast<long>(p[a])) + (a == 2 ? "\n" : " ");
        binary += encode(t.ply_name, p[a], false);
      }
    }
    expect_points(read_cloud(dir.write(name + "_ascii.pcd", ascii)), points, name + " ascii");
    expect_points(read_cloud(dir.write(name + "_binary.pcd", binary)), points, name + " binary");
  }
}

TEST(PcdTypes, DoubleBinaryKeepsItsPrecisionWithIntensityAndPadding) {
  TempDir dir;
  // A record of float64 x y z, a float32 intensity and 4 padding bytes of an unknown field.
  std::string text =
      "VERSION 0.7\nFIELDS x y z intensity _\nSIZE 8 8 8 4 4\nTYPE F F F F U\nCOUNT 1 1 1 1 1\nWIDTH 1\n"
      "HEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n";
  text += encode("double", 654321.123456789, false) + encode("double", -1e-7, false) +
          encode("double", 2.5, false) + encode("float", 0.25, false) + std::string(4, '\x7f');
  text += encode("double", 1.0, false) + encode("double", 2.0, false) + encode("double", 3.0, false) +
          encode("float", 0.5, false) + std::string(4, '\0');
  const PointCloud cloud = read_cloud(dir.write("precise.pcd", text));
  expect_points(cloud, {{654321.123456789, -1e-7, 2.5}, {1, 2, 3}}, "F8 with intensity");
  ASSERT_EQ(cloud.intensity.size(), 2u);
  EXPECT_EQ(cloud.intensity[1], 0.5f);
}

}  // namespace
}  // namespace topomap::io
