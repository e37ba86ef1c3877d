// PLY and PCD files whose header lies or whose body is broken: each is an IoError naming the file and the
// line (or byte), saying what was expected and what was found, in well under a second, never an allocation
// of what the header claims, never a crash, never points made of zeros.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>

#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::io {
namespace {

using testing::TempDir;

/// The message of the IoError reading `path` throws, checked to come within a second.
std::string read_error(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  const std::string message = testing::error_of<IoError>([&] { read_cloud(path); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0) << path;
  EXPECT_NE(message.find(path), std::string::npos) << "no error, or not naming the file: '" << message << "'";
  return message;
}

void expect_has(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

std::string pcd(const std::string& points, const std::string& data, const std::string& body) {
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + points +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + points + "\nDATA " + data + "\n" + body;
}

std::string ply(const std::string& format, const std::string& count, const std::string& more,
                const std::string& body) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + count +
         "\nproperty float x\nproperty float y\nproperty float z\n" + more + "end_header\n" + body;
}

const std::string kTwoFloatPoints(24, '\0');

TEST(CloudHeaderClaims, PcdPointCountsTheFileCannotHoldAreRefusedAtThePointsLine) {
  TempDir dir;
  for (const std::string count : {"100000000", "2147483648", "4294967296", "18446744073709551615"}) {
    for (const std::string data : {"binary", "ascii"}) {
      const std::string path =
          dir.write("claim.pcd", pcd(count, data, data == "ascii" ? "1 2 3\n" : kTwoFloatPoints));
      const std::string message = read_error(path);
      expect_has(message, path + ":9:");
      expect_has(message, "POINTS " + count);
      expect_has(message, "file size");
    }
  }
}

TEST(CloudHeaderClaims, PlyCountsTheFileCannotHoldAreRefusedAtTheElementLine) {
  TempDir dir;
  for (const std::string count : {"100000000", "2147483648", "18446744073709551615"}) {
    for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
      const std::string path =
          dir.write("claim.ply", ply(format, count, "", format == "ascii" ? "1 2 3\n" : kTwoFloatPoints));
      const std::string message = read_error(path);
      expect_has(message, path + ":3:");
      expect_has(message, "element vertex " + count);
      expect_has(message, "file size");
    }
  }
  // Another element than the vertices: PCL reads it too, so its claim counts as well.
  const std::string path = dir.write(
      "faces.ply", ply("binary_little_endian", "2",
                       "element face 2000000000\nproperty list uchar int vertex_indices\n", kTwoFloatPoints));
  const std::string message = read_error(path);
  expect_has(message, path + ":7:");
  expect_has(message, "element face 2000000000");
}

TEST(CloudHeaderClaims, CountsThatAreNotWholeNumbersNameTheLine) {
  TempDir dir;
  for (const std::string count : {"-1", "1e8", "99999999999999999999999", "abc", "3.5"}) {
    const std::string message = read_error(dir.write("c.pcd", pcd(count, "ascii", "1 2 3\n")));
    expect_has(message, ":6:");  // WIDTH comes first
    expect_has(message, "expected a whole number");
    expect_has(read_error(dir.write("c.ply", ply("ascii", count, "", "1 2 3\n"))), ":3:");
  }
}

TEST(CloudHeaderClaims, CompressedPcdWhoseSizesLieIsRefused) {
  TempDir dir;
  const auto compressed = [&](std::uint32_t packed, std::uint32_t unpacked) {
    std::string sizes(8, '\0');
    std::memcpy(sizes.data(), &packed, 4);
    std::memcpy(sizes.data() + 4, &unpacked, 4);
    return dir.write("z.pcd", pcd("1000", "binary_compressed", sizes + std::string(20, 'a')));
  };
  expect_has(read_error(compressed(20, 4000000000u)), "unpacks to 4000000000");
  expect_has(read_error(compressed(4000000000u, 12000)), "compressed block of 4000000000 bytes");
  expect_has(read_error(compressed(20, 12000)), "LZF expands at most");
  expect_has(read_error(dir.write("short.pcd", pcd("1", "binary_compressed", "abc"))), ":10:");
}

TEST(CloudHeaderShape, InconsistentPcdHeadersNameTheLineAndWhatWasExpected) {
  TempDir dir;
  const auto header = [&](const std::string& fields, const std::string& size, const std::string& type,
                          const std::string& count) {
    return dir.write("h.pcd", "FIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " + count +
                                  "\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  };
  expect_has(read_error(header("x y z", "4 4", "F F F", "1 1 1")), ":2: SIZE has 2 values");
  expect_has(read_error(header("x y z", "4 4 4", "F F F", "1 1 1 1")), ":4: COUNT has 4 values");
  expect_has(read_error(header("x y z", "2 4 4", "F F F", "1 1 1")), ":3: field 'x' has TYPE F and SIZE 2");
  expect_has(read_error(header("x y z", "4 4 16", "U U U", "1 1 1")), "SIZE 16");
  expect_has(read_error(header("x y z", "4 4 4", "F F D", "1 1 1")), "TYPE D");
  expect_has(read_error(header("x y w", "4 4 4", "F F F", "1 1 1")), ":1: FIELDS names 'z' 0 times");
  expect_has(read_error(header("x y z x", "4 4 4 4", "F F F F", "1 1 1 1")), "names 'x' 2 times");
  expect_has(read_error(header("x y z", "4 4 4", "F F F", "3 1 1")), ":4: field 'x' has COUNT 3");
  // A COUNT that would make the record table itself enormous, with POINTS 0 so no size check applies.
  expect_has(read_error(dir.write("n.pcd",
                                  "FIELDS x y z w\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 "
                                  "1000000000000\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n")),
             ":4: field 'w' has COUNT 1000000000000: expected 1 to 4096");
  expect_has(read_error(header("x y z", "4 4 4", "F F F", "1 0 1")), ":4: field 'y' has COUNT 0");
  const std::string wh =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 2\nPOINTS 2\n"
      "DATA ascii\n1 2 3\n4 5 6\n";
  expect_has(read_error(dir.write("wh.pcd", wh)), ":7: POINTS 2 is not WIDTH x HEIGHT = 2 x 2");
  expect_has(read_error(dir.write("d.pcd", pcd("1", "text", "1 2 3\n"))), ":10: DATA 'text'");
  expect_has(read_error(dir.write("twice.pcd", "FIELDS x y z\n" + pcd("1", "ascii", "1 2 3\n"))),
             ":3: second FIELDS line (the first is line 1)");
}

TEST(CloudHeaderShape, InconsistentPlyHeadersNameTheLineAndWhatWasExpected) {
  TempDir dir;
  const auto file = [&](const std::string& text) { return dir.write("h.ply", text); };
  expect_has(read_error(file("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                             "end_header\n1 2\n")),
             ":3: element vertex has no scalar property 'z'");
  expect_has(read_error(file("ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\n")),
             ":4: property type 'real'");
  expect_has(read_error(file("ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\n")),
             ":3: property before any 'element'");
  expect_has(read_error(file("ply\nformat text 1.0\nelement vertex 0\nend_header\n")),
             ":2: expected 'format");
  expect_has(read_error(file("ply\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                             "end_header\n")),
             ":6: header ends without 'format'");
  expect_has(read_error(file("ply\nformat ascii 1.0\nelement face 0\nend_header\n")),
             ":4: header ends without 'element vertex'");
  expect_has(read_error(file(ply("ascii", "1", "property float x\n", "1 2 3 4\n"))),
             ":7: element vertex has a second property 'x'");
  expect_has(read_error(file("ply\nformat ascii 1.0\nvertex 3\n")), ":3: unknown header keyword 'vertex'");
  expect_has(read_error(file("PLY\n")), ":1: not a PLY file");
  expect_has(read_error(file("ply\n" + std::string(10000, 'c'))), ":2: header line longer than");
  expect_has(read_error(file("ply\nformat ascii 1.0\n")), "no 'end_header'");
  expect_has(read_error(dir.write("e.pcd", "")), "no 'DATA'");
}

TEST(CloudBody, AsciiValuesThatAreNotNumbersOfTheirTypeNameTheLineAndTheProperty) {
  TempDir dir;
  const std::string lines = "1.000000 2.000000 3.000000\n4.000000 5.000000 6.000000\n";
  // Two lines of data where the header says three: long enough to pass the size check.
  expect_has(read_error(dir.write("short.ply", ply("ascii", "3", "", lines))),
             ":9: the file ends before vertex 3 of 3 (element declared on line 3)");
  expect_has(read_error(dir.write("short.pcd", pcd("3", "ascii", lines))),
             ":12: the file ends before point 3 of 3 (element declared on line 9)");
  // PCL read each of these as 0 (or wrapped it) without a word: a point the map would be "free" of.
  struct Case {
    std::string type, second_line, what;  // `what` follows "vertex 2 of 2" (PLY) or "point 2 of 2" (PCD)
  };
  const Case cases[] = {
      {"float", "4 five 6", ", property 'y': 'five' is not a 4-byte float"},
      {"float", "40 50", ": the line ends before property 'z' (found 2 values)"},
      {"float", "4 5 6 7", ": 4 values where the header declares 3"},
      {"float", "4 5 1e50", ", property 'z': '1e50' is not a 4-byte float"},
      {"uchar", "4 300 6", ", property 'y': '300' is not a 1-byte unsigned integer in its range"},
      {"uchar", "4 -5 6", ", property 'y': '-5' is not a 1-byte unsigned integer"},
      {"short", "4 5 6.5", ", property 'z': '6.5' is not a 2-byte signed integer"},
      {"char", "4 -129 6", ", property 'y': '-129' is not a 1-byte signed integer"},
      {"int", "4 nan 6", ", property 'y': 'nan' is not a 4-byte signed integer"},
      {"double", "4 5 0x10", ", property 'z': '0x10' is not a 8-byte float"}};
  for (const Case& c : cases) {
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 2\nproperty " + c.type +
                               " x\nproperty " + c.type + " y\nproperty " + c.type + " z\nend_header\n";
    expect_has(read_error(dir.write("bad.ply", header + "1 2 3\n" + c.second_line + "\n")),
               ":9: vertex 2 of 2" + c.what);
    const char* pcd_type = c.type == "float"    ? "F 4"
                           : c.type == "double" ? "F 8"
                           : c.type == "uchar"  ? "U 1"
                           : c.type == "short"  ? "I 2"
                           : c.type == "char"   ? "I 1"
                                                : "I 4";
    const std::string t(1, pcd_type[0]), z(pcd_type + 2);
    const std::string pcd_text = "FIELDS x y z\nSIZE " + z + " " + z + " " + z + "\nTYPE " + t + " " + t +
                                 " " + t + "\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n" +
                                 c.second_line + "\n";
    expect_has(read_error(dir.write("bad.pcd", pcd_text)), ":10: point 2 of 2" + c.what);
  }
  expect_has(read_error(dir.write("extra.pcd", pcd("1", "ascii", "1 2 3\n4 5 6\n"))),
             ":12: a data line after the 1 points the header declares");
  // Faces before the vertices are read and checked too; faces after them are not needed.
  expect_has(read_error(dir.write("faces.ply",
                                  "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\n"
                                  "element vertex 1\nproperty float x\nproperty float y\n"
                                  "property float z\nend_header\n3 0 1\n1 2 3\n")),
             ":10: face 1 of 1: the line ends before item of list 'v'");
  // Binary faces before the vertices with a list longer than the file: the header's minimum (an empty
  // list) allows it, the reader finds it at its byte.
  const std::string faces = std::string(1, '\xc8') + kTwoFloatPoints;
  const std::string path =
      dir.write("faces.ply",
                "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int v\n"
                "element vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n" +
                    faces);
  const std::string header_bytes = std::to_string(std::filesystem::file_size(path) - faces.size());
  expect_has(read_error(path),
             path + ": byte " + std::to_string(std::stoul(header_bytes) + 1) +
                 ": face 1 of 1, list 'v' of 200 items needs 800 bytes, the file has 24 left");
}

/// `bytes` as an LZF stream of literal runs only (a control byte below 32 is a run of that + 1 bytes), as
/// lzf_compress may write incompressible data: enough for the PCD reader, whose unpacker takes any stream.
std::string lzf_literals(const std::string& bytes) {
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 32) {
    const std::string run = bytes.substr(i, 32);
    out += static_cast<char>(run.size() - 1);
    out += run;
  }
  return out;
}

template <typename T>
std::string raw(std::initializer_list<T> values) {
  std::string s;
  for (T v : values) s.append(reinterpret_cast<const char*>(&v), sizeof v);
  return s;
}

std::string compressed_block(const std::string& stream, std::uint32_t unpacked) {
  std::string sizes(8, '\0');
  const auto packed = static_cast<std::uint32_t>(stream.size());
  std::memcpy(sizes.data(), &packed, 4);
  std::memcpy(sizes.data() + 4, &unpacked, 4);
  return sizes + stream;
}

TEST(CloudBinary, CompressedPcdIsFieldMajorWithCountsAndIntensity) {
  TempDir dir;
  // Fields n (COUNT 2, uint8), x, y, z (float64), intensity (float32), two points; unpacked field-major:
  // all n values, then all x, all y, all z, all intensities.
  const std::string unpacked = raw<std::uint8_t>({1, 2, 3, 4}) + raw<double>({1.5, -4.0}) +
                               raw<double>({2.25, 5.0}) + raw<double>({3.0, 1e-3}) + raw<float>({0.5f, 7.0f});
  const std::string header =
      "FIELDS n x y z intensity\nSIZE 1 8 8 8 4\nTYPE U F F F F\nCOUNT 2 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "POINTS 2\nDATA binary_compressed\n";
  const PointCloud cloud =
      read_cloud(dir.write("z.pcd", header + compressed_block(lzf_literals(unpacked),
                                                              static_cast<std::uint32_t>(unpacked.size()))));
  ASSERT_EQ(cloud.points.size(), 2u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3d(1.5, 2.25, 3.0));
  EXPECT_EQ(cloud.points[1], Eigen::Vector3d(-4.0, 5.0, 1e-3));
  ASSERT_EQ(cloud.intensity.size(), 2u);
  EXPECT_EQ(cloud.intensity[1], 7.0f);
  // A stream that does not unpack (a back-reference before its start; one run too short) is an error.
  for (const std::string& stream :
       {std::string("\x20\x40") + unpacked, lzf_literals(unpacked.substr(0, 40))}) {
    const std::string path =
        dir.write("bad.pcd", header + compressed_block(stream, static_cast<std::uint32_t>(unpacked.size())));
    const std::string message = read_error(path);
    expect_has(message, "the compressed block unpacks to");
    expect_has(message, "not the 60 of POINTS 2");
  }
}

/// The same 4-byte values with each one's bytes reversed.
std::string big_endian(std::string bytes) {
  for (std::size_t i = 0; i + 4 <= bytes.size(); i += 4)
    std::reverse(bytes.begin() + i, bytes.begin() + i + 4);
  return bytes;
}

TEST(CloudNonFinite, EveryPcdAndPlyEncodingCountsTheNonFinitePointsItDrops) {
  TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::string binary = raw<float>({1, 2, 3, nan, 0, 0, 0, inf, 0, 4, 5, 6, 0, 0, -inf});
  for (const std::string& path :
       {dir.write("n.pcd", pcd("5", "binary", binary)),
        dir.write("n.ply", ply("binary_little_endian", "5", "", binary)),
        dir.write("a.pcd", pcd("5", "ascii", "1 2 3\nnan 0 0\n0 nan 0\n4 5 6\n0 0 nan\n")),
        dir.write("a.ply", ply("ascii", "5", "", "1 2 3\nNaN 0 0\n0 inf 0\n4 5 6\n0 0 -nan\n")),
        dir.write("b.ply", ply("binary_big_endian", "5", "", big_endian(binary)))}) {
    const PointCloud cloud = read_cloud(path);
    ASSERT_EQ(cloud.points.size(), 2u) << path;
    EXPECT_EQ(cloud.dropped_nonfinite, 3u) << path;
    EXPECT_EQ(cloud.points[1], Eigen::Vector3d(4, 5, 6)) << path;
  }
}

TEST(CloudFileKinds, DirectoriesAndFifosAreRefusedByKind) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "d.ply");
  expect_has(read_error(dir.file("d.ply")), "directory");
  std::filesystem::create_directories(dir.path() / "d.pcd");
  expect_has(read_error(dir.file("d.pcd")), "directory");
}

}  // namespace
}  // namespace topomap::io
