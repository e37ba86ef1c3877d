// Map file: save then load gives the same map, the same bytes every time, atomic writes, and every kind
// of damage reported with its place instead of a crash.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "io/error.hpp"
#include "map_test_support.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/mapfile/map_file_bytes.hpp"
#include "mapping/mapfile/map_file_layout.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::mapping {
namespace {

using testing::expect_same_map;
using testing::small_map;

constexpr std::size_t kHeaderAt = map_file::kPreambleBytes;  // version 2: the header follows the preamble

std::uint32_t header_length(const std::string& bytes) {
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + map_file::kHeaderLengthAt, 4);
  return length;
}

/// The file's header, parsed, and where its data section starts.
nlohmann::json header_of(const std::string& bytes, std::size_t* data_begin = nullptr) {
  const std::uint32_t length = header_length(bytes);
  if (data_begin != nullptr) *data_begin = (kHeaderAt + length + 7) / 8 * 8;
  return nlohmann::json::parse(bytes.substr(kHeaderAt, length));
}

/// `bytes` with the preamble's header checksum recomputed, after a test changed the header on purpose.
std::string with_header_checksum(std::string bytes) {
  const std::uint64_t sum = map_file::checksum(bytes.data() + kHeaderAt, header_length(bytes));
  std::memcpy(bytes.data() + map_file::kHeaderChecksumAt, &sum, sizeof sum);
  return bytes;
}

/// Byte offset of record `record` of block `name`.
std::size_t record_offset(const std::string& bytes, const std::string& name, std::size_t record) {
  std::size_t data_begin = 0;
  const nlohmann::json header = header_of(bytes, &data_begin);
  for (const auto& block : header["blocks"]) {
    if (block["name"] == name) {
      return data_begin + block["offset"].get<std::size_t>() +
             record * block["record_bytes"].get<std::size_t>();
    }
  }
  ADD_FAILURE() << "no block " << name;
  return 0;
}

/// Overwrites bytes at `offset` with `value`.
template <typename T>
std::string raw_patched(std::string bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
  return bytes;
}

/// Overwrites bytes at `offset` with `value`, then fixes the block checksums so that only the
/// semantic check can catch the change.
template <typename T>
std::string patched(std::string bytes, std::size_t offset, T value) {
  bytes = raw_patched(bytes, offset, value);
  std::size_t data_begin = 0;
  const nlohmann::json header = header_of(bytes, &data_begin);
  for (const auto& block : header["blocks"]) {
    const std::size_t begin = data_begin + block["offset"].get<std::size_t>();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx",
                  static_cast<unsigned long long>(
                      map_file::checksum(bytes.data() + begin, block["bytes"].get<std::size_t>())));
    const std::string stored = block["checksum"].get<std::string>();
    const std::size_t at = bytes.find(stored);
    if (at < data_begin) bytes.replace(at, 16, hex);
  }
  return with_header_checksum(bytes);
}

/// The same data section under a different header.
std::string with_header(const std::string& bytes, const nlohmann::json& header) {
  std::size_t data_begin = 0;
  header_of(bytes, &data_begin);
  const std::string text = header.dump(1);
  std::string out = bytes.substr(0, map_file::kHeaderLengthAt);
  const auto length = static_cast<std::uint32_t>(text.size());
  out.append(reinterpret_cast<const char*>(&length), 4);
  out.append(8, '\0');  // the header checksum, set below
  out += text;
  out.resize((out.size() + 7) / 8 * 8, '\0');
  return with_header_checksum(out + bytes.substr(data_begin));
}

/// decode_map must throw io::IoError naming the file and containing `expected`.
void expect_rejected(const std::string& bytes, const std::string& expected) {
  try {
    decode_map(bytes, "damaged.topomap");
    ADD_FAILURE() << "accepted a file that should fail with: " << expected;
  } catch (const io::IoError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("damaged.topomap: ", 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
}

TEST(MapFile, SaveThenLoadGivesTheSameMapWithAllPoints) {
  topomap::testing::TempDir dir;
  const TopoMap map = small_map();
  MapSaveOptions options;
  options.all_points = true;
  save_map(dir.file("map.topomap"), map, options);
  expect_same_map(map, load_map(dir.file("map.topomap")));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1)
      << "temporary file left behind";
}

TEST(MapFile, ReferencedPointsOnlyKeepTheGeometryAndTheReferences) {
  TopoMap map = small_map();
  map.keyframes[1].points_local.push_back({30.0, 30.0, 0.0});  // referenced by nobody: dropped
  const TopoMap loaded = decode_map(encode_map(map), "map");
  ASSERT_EQ(loaded.keyframes.size(), map.keyframes.size());
  EXPECT_EQ(loaded.keyframes[1].points_local.size(), map.keyframes[1].points_local.size() - 1);
  for (std::size_t k = 0; k < map.polytopes.size(); ++k) {
    EXPECT_EQ(loaded.polytopes[k].A_world, map.polytopes[k].A_world);
    for (const PoseSet poses : {PoseSet::optimised, PoseSet::odometry}) {
      Eigen::MatrixX3d A_original, A_loaded;
      Eigen::VectorXd b_original, b_loaded;
      halfspaces_world(map, map.polytopes[k], poses, A_original, b_original);
      halfspaces_world(loaded, loaded.polytopes[k], poses, A_loaded, b_loaded);
      EXPECT_EQ(A_original, A_loaded) << "polytope " << k;  // the re-indexed references hit the same points
      EXPECT_EQ(b_original, b_loaded) << "polytope " << k;
    }
  }
  EXPECT_EQ(encode_map(loaded), encode_map(map));
}

TEST(MapFile, SameMapGivesTheSameBytes) {
  topomap::testing::TempDir dir;
  const TopoMap map = small_map();
  save_map(dir.file("a.topomap"), map);
  save_map(dir.file("a.topomap"), map);  // replaces the existing file
  std::ifstream in(dir.file("a.topomap"), std::ios::binary);
  const std::string on_disk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(on_disk, encode_map(small_map()));
  EXPECT_EQ(encode_map(load_map(dir.file("a.topomap"))), on_disk);
}

TEST(MapFile, SaveRemovesTemporariesOfDeadRunsOnly) {
  topomap::testing::TempDir dir;
  // A process that has exited and been waited for: its PID names no process (until reused, which the
  // kernel does not do at once).
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ASSERT_EQ(::waitpid(dead, nullptr, 0), dead);
  const std::string stale = dir.file(".map.topomap.tmp-" + std::to_string(dead));
  const std::string live = dir.file(".map.topomap.tmp-1");                           // init never exits
  const std::string other = dir.file(".other.topomap.tmp-" + std::to_string(dead));  // another map's
  for (const std::string& f : {stale, live, other}) std::ofstream(f) << "partial";
  save_map(dir.file("map.topomap"), small_map());
  EXPECT_FALSE(std::filesystem::exists(stale)) << "a dead run's temporary file was left";
  EXPECT_TRUE(std::filesystem::exists(live)) << "a live process's temporary file was removed";
  EXPECT_TRUE(std::filesystem::exists(other)) << "another map's temporary file was removed";
  EXPECT_EQ(encode_map(load_map(dir.file("map.topomap"))), encode_map(small_map()));
}

TEST(MapFile, FailedSaveLeavesNothingAndNamesTheFile) {
  topomap::testing::TempDir dir;
  const std::string path = dir.file("missing_folder/map.topomap");
  try {
    save_map(path, small_map());
    ADD_FAILURE() << "saved into a missing folder";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_map(dir.file("nothing.topomap")), io::IoError);
  EXPECT_THROW(load_map(dir.path().string()), io::IoError);  // a folder
}

TEST(MapFile, EncodeRefusesAnInconsistentMap) {
  TopoMap map = small_map();
  map.polytopes[2].star_vertices.push_back({1, 100000});
  EXPECT_THROW(encode_map(map), std::invalid_argument);
}

TEST(MapFile, EveryTruncationIsReported) {
  const std::string bytes = encode_map(small_map());
  for (std::size_t length = 0; length < bytes.size(); length += (length < 400 ? 1 : 97)) {
    EXPECT_THROW(decode_map(bytes.substr(0, length), "cut"), io::IoError) << "length " << length;
  }
}

TEST(MapFile, PreambleProblems) {
  const std::string bytes = encode_map(small_map());
  expect_rejected("TOPO", "preamble");
  expect_rejected("NOTAMAP" + bytes.substr(7), "byte 0: not a topomap map file");
  expect_rejected(raw_patched(bytes, 8, std::uint32_t{3}),
                  "byte 8: format version 3, this build reads versions 1 to 2: the file was written by a "
                  "newer topomap");
  expect_rejected(raw_patched(bytes, 8, std::uint32_t{0}), "byte 8: format version 0");
  expect_rejected(raw_patched(bytes, 12, std::uint32_t{1u << 30}), "byte 12: header length");
  expect_rejected(bytes.substr(0, 20), "preamble (24 bytes needed)");
  std::string not_json = bytes;
  not_json[kHeaderAt] = '#';
  expect_rejected(with_header_checksum(not_json), "byte 24: header: not valid JSON");
}

// Version 2 covers the JSON header with a checksum: a flipped byte in `source` or in the configuration
// used to load silently (the blocks had checksums, the header none).
TEST(MapFile, AnyChangedHeaderByteFailsTheHeaderChecksum) {
  const std::string bytes = encode_map(small_map());
  const std::string text = bytes.substr(kHeaderAt, header_length(bytes));
  for (const char* inside : {"\"source\": \"", "\"configuration_yaml\": \"", "\"points_stored\": \""}) {
    const std::size_t at = text.find(inside);
    ASSERT_NE(at, std::string::npos) << inside;
    std::string damaged = bytes;
    damaged[kHeaderAt + at + std::strlen(inside)] ^= 0x01;  // the first character of the value
    expect_rejected(damaged, "byte 16: header: checksum");
  }
  for (std::size_t at = 0; at < text.size(); at += 7) {
    std::string damaged = bytes;
    damaged[kHeaderAt + at] ^= 0x20;
    EXPECT_THROW(decode_map(damaged, "flipped"), io::IoError) << "header byte " << at;
  }
}

// Maps written before the header checksum (version 1: a 16-byte preamble) still load, unchanged.
TEST(MapFile, VersionOneFilesAreStillRead) {
  const TopoMap map = small_map();
  std::string bytes = encode_map(map);
  std::string text = bytes.substr(kHeaderAt, header_length(bytes));
  const std::size_t at = text.find("\"version\": 2");
  ASSERT_NE(at, std::string::npos);
  text[at + 11] = '1';
  std::string v1 =
      bytes.substr(0, map_file::kHeaderChecksumAt) + text + bytes.substr(kHeaderAt + text.size());
  const std::uint32_t one = 1;
  std::memcpy(v1.data() + map_file::kVersionAt, &one, sizeof one);
  ASSERT_EQ(v1.size(), bytes.size() - 8);
  expect_same_map(map, decode_map(v1, "old.topomap"));
}

TEST(MapFile, HeaderProblemsNameTheirJsonPointer) {
  const std::string bytes = encode_map(small_map());
  nlohmann::json header = header_of(bytes);
  nlohmann::json wrong = header;
  wrong["version"] = "1";
  expect_rejected(with_header(bytes, wrong), "header /version: has type string");
  wrong = header;
  wrong["blocks"][3]["records"] = 5;
  expect_rejected(with_header(bytes, wrong), "header /blocks/3/bytes: is not records x record_bytes");
  wrong = header;
  wrong["blocks"][9]["offset"] = wrong["blocks"][9]["offset"].get<std::uint64_t>() + 8000000;
  expect_rejected(with_header(bytes, wrong), "header /blocks/9/offset: block lies outside the file");
  wrong = header;
  wrong.erase("source");
  expect_rejected(with_header(bytes, wrong), "header /source: missing");
  wrong = header;
  wrong["points_stored"] = "some";
  expect_rejected(with_header(bytes, wrong), "header /points_stored: is not");
  expect_rejected(with_header(bytes, nlohmann::json::array()), "header /: is not an object");
}

TEST(MapFile, CorruptBytesFailTheChecksum) {
  std::string bytes = encode_map(small_map());
  bytes[record_offset(bytes, "points", 3) + 2] ^= 0x10;
  expect_rejected(bytes, "block points: checksum");
}

TEST(MapFile, IndexOutOfRangeIsReportedAtItsByte) {
  const std::string bytes = encode_map(small_map());
  const std::size_t anchor = record_offset(bytes, "polytopes", 4) + 4;
  expect_rejected(
      patched(bytes, anchor, std::uint32_t{77}),
      "byte " + std::to_string(anchor) + ": polytope 4: anchor keyframe 77 out of range (6 keyframes)");
  const std::size_t star = record_offset(bytes, "star_vertices", 2);
  expect_rejected(patched(bytes, star + 4, std::uint32_t{9999}),
                  "byte " + std::to_string(star) + ": polytope 0 star vertex");
  const std::size_t edge = record_offset(bytes, "edges", 1);
  expect_rejected(patched(bytes, edge + 4, std::uint32_t{6}),
                  "byte " + std::to_string(edge) + ": edge 1: joins polytopes");
  const std::size_t kind = record_offset(bytes, "plane_refs", 7);
  expect_rejected(patched(bytes, kind, std::uint8_t{9}), "plane kind 9 is not 0..4");
  const std::size_t range = record_offset(bytes, "polytopes", 1) + 176;
  expect_rejected(patched(bytes, range, std::uint64_t{1}), "box points [1, +8) are not the next records");
}

TEST(MapFile, NonFiniteAndNonUnitNumbersAreReported) {
  const std::string bytes = encode_map(small_map());
  const std::size_t offset = record_offset(bytes, "halfspaces", 5) + 24;
  expect_rejected(patched(bytes, offset, std::numeric_limits<double>::quiet_NaN()),
                  "byte " + std::to_string(offset) + ": polytope 0 plane 5 offset: number is not finite");
  expect_rejected(patched(bytes, record_offset(bytes, "halfspaces", 9), 0.5), "normal has length");
  expect_rejected(patched(bytes, record_offset(bytes, "keyframes", 2) + 40, 3.0),
                  "keyframe 2 odometry pose: pose is not a rotation");
  expect_rejected(patched(bytes, record_offset(bytes, "points", 0), std::numeric_limits<double>::infinity()),
                  "not finite");
}

TEST(MapFile, EmptyPolytopeIsReported) {
  const std::string bytes = encode_map(small_map());
  expect_rejected(patched(bytes, record_offset(bytes, "polytopes", 3) + 160, -1.0),
                  "polytope 3: empty polytope");
  // Interior claims more depth than the halfspaces give it.
  expect_rejected(patched(bytes, record_offset(bytes, "polytopes", 3) + 160, 50.0),
                  "interior point is not inside");
}

TEST(MapFile, RandomDamageNeverEscapesAsAnythingButIoError) {
  const std::string bytes = encode_map(small_map());
  std::size_t data_begin = 0;
  header_of(bytes, &data_begin);
  std::mt19937 random(11);
  std::uniform_int_distribution<std::size_t> where(data_begin, bytes.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  std::size_t rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto byte =
        static_cast<std::uint8_t>(value(random));  // drawn first, as GCC evaluated the arguments
    const std::size_t at = where(random);
    const std::string damaged = patched(bytes, at, byte);
    try {
      decode_map(damaged, "random");
    } catch (const io::IoError&) {
      ++rejected;
    }  // any other exception type fails the test
  }
  EXPECT_GT(rejected, 100u);  // many bytes are free (coordinates); flags, ids and ranges are not
}

// Found by fuzzing (docs/reliability.md, "Fuzzing"): the reference slots a plane kind does not use were
// re-indexed as point 0 of keyframe 0, a read out of bounds when that keyframe has no points.
TEST(MapFile, KeyframeWithoutPointsSavesAndLoads) {
  SyntheticMapOptions options;
  options.columns = 1;  // one box polytope: box planes only, no keyframe points at all
  const TopoMap map = make_synthetic_map(options);
  ASSERT_TRUE(map.keyframes[0].points_local.empty());
  for (const bool all_points : {false, true}) {
    MapSaveOptions save;
    save.all_points = all_points;
    expect_same_map(map, decode_map(encode_map(map, save), "no_points.topomap"));
  }
}

// Found by fuzzing (docs/reliability.md, "Fuzzing"): a header number beyond the range of double is
// nlohmann's out_of_range, not its parse_error, and escaped decode_map as a foreign exception.
TEST(MapFile, HeaderNumberBeyondDoubleIsReported) {
  const std::string bytes = encode_map(small_map());
  const std::uint32_t length = header_length(bytes);
  std::string text = bytes.substr(kHeaderAt, length);
  const std::size_t at = text.find("\"version\": 2");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 12, "e999");
  const auto new_length = static_cast<std::uint32_t>(text.size());
  const std::string damaged = with_header_checksum(
      bytes.substr(0, map_file::kHeaderLengthAt) +
      std::string(reinterpret_cast<const char*>(&new_length), sizeof new_length) +
      bytes.substr(map_file::kHeaderChecksumAt, 8) + text + bytes.substr(kHeaderAt + length));
  expect_rejected(damaged, "byte 24: header: not valid JSON");
  expect_rejected(damaged, "number overflow");
}

// Found while writing the fuzz target, confirmed by it under AddressSanitizer (docs/reliability.md,
// "Fuzzing"): the halfspaces block's record count was never checked against the plane references, so
// fewer halfspaces read into the next blocks, or past the end of the file when none followed.
TEST(MapFile, HalfspaceCountMustMatchThePlanes) {
  const std::string bytes = encode_map(small_map());
  std::size_t data_begin = 0;
  nlohmann::json header = header_of(bytes, &data_begin);
  nlohmann::json& halfspaces = header["blocks"][7];
  ASSERT_EQ(halfspaces["name"], "halfspaces");
  halfspaces["records"] = halfspaces["records"].get<std::uint64_t>() - 1;
  halfspaces["bytes"] = halfspaces["bytes"].get<std::uint64_t>() - 32;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(
                    map_file::checksum(bytes.data() + data_begin + halfspaces["offset"].get<std::size_t>(),
                                       halfspaces["bytes"].get<std::size_t>())));
  halfspaces["checksum"] = hex;
  expect_rejected(with_header(bytes, header), "block halfspaces: has");
  // And no reader of records reaches past the end of the bytes it reads.
  const std::string five(5, '\0');
  EXPECT_THROW(map_file::ByteReader(five, 0, 8, "short"), io::IoError);
}

}  // namespace
}  // namespace topomap::mapping
