// Atomic output files and the path checks made before reading or writing.
#include "io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/file_size_limit.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::io {
namespace {

using testing::TempDir;
namespace fs = std::filesystem;

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t entries(const fs::path& folder) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}

using ::topomap::testing::FileSizeLimit;

TEST(AtomicFile, WritesNewAndReplacesExisting) {
  TempDir dir;
  const std::string path = dir.file("out.txt");
  write_file_atomically(path, "first");
  EXPECT_EQ(contents(path), "first");
  write_file_atomically(path, "second, longer");
  EXPECT_EQ(contents(path), "second, longer");
  EXPECT_EQ(entries(dir.path()), 1u) << "no temporary file is left behind";
}

TEST(AtomicFile, FailedWriteLeavesThePreviousFileByteIdentical) {
  TempDir dir;
  const std::string path = dir.write("metrics.json", "{\"good\": true}\n");
  std::string message;
  {
    FileSizeLimit limit(64);
    message = testing::error_of<IoError>([&] { write_file_atomically(path, std::string(4096, 'x')); });
  }
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("cannot write"), std::string::npos) << message;
  EXPECT_EQ(contents(path), "{\"good\": true}\n");
  EXPECT_EQ(entries(dir.path()), 1u) << "the temporary file is removed";
}

TEST(AtomicFileGroup, AFailureWhileWritingLeavesEveryFileOfTheGroupUnchanged) {
  TempDir dir;
  const std::string map = dir.write("map.topomap", "old map");
  const std::string metrics = dir.write("metrics.json", "old metrics");
  std::string message;
  {
    // The map (small) fits under the limit, the metrics (large) do not: nothing may be renamed.
    FileSizeLimit limit(64);
    message = testing::error_of<IoError>([&] {
      write_files_atomically({{map, "new map"}, {metrics, std::string(4096, 'x')}});
    });
  }
  EXPECT_NE(message.find(metrics), std::string::npos) << message;
  EXPECT_EQ(contents(map), "old map") << "a file of the new run beside one of the old";
  EXPECT_EQ(contents(metrics), "old metrics");
  EXPECT_EQ(entries(dir.path()), 2u) << "the temporaries are removed";
  write_files_atomically({{map, "new map"}, {metrics, "new metrics"}});
  EXPECT_EQ(contents(map), "new map");
  EXPECT_EQ(contents(metrics), "new metrics");
  EXPECT_EQ(entries(dir.path()), 2u);
}

volatile std::sig_atomic_t terminations = 0;
volatile std::sig_atomic_t terminations_seen_between_renames = 0;

TEST(AtomicFileGroup, ASignalBetweenTheRenamesTakesEffectOnlyAfterTheLast) {
  TempDir dir;
  const std::string a = dir.write("map.topomap", "old"), b = dir.write("metrics.json", "old");
  terminations = 0;
  const auto previous = std::signal(SIGTERM, [](int) { terminations = terminations + 1; });
  detail::between_renames_for_tests = [] {
    std::raise(SIGTERM);  // as a second Ctrl-C would arrive while the outputs are being replaced
    terminations_seen_between_renames = terminations;
  };
  write_files_atomically({{a, "new"}, {b, "new"}});
  detail::between_renames_for_tests = nullptr;
  EXPECT_EQ(terminations_seen_between_renames, 0) << "the signal's action ran between two renames";
  EXPECT_EQ(terminations, 1) << "the deferred signal was not raised again after the group";
  EXPECT_EQ(contents(a), "new");
  EXPECT_EQ(contents(b), "new");
  std::raise(SIGTERM);  // after the group the previous action is back
  EXPECT_EQ(terminations, 2);
  std::signal(SIGTERM, previous);
}

TEST(AtomicFile, WritersOfIoGoThroughIt) {
  TempDir dir;
  PointCloud cloud;
  cloud.points.assign(1000, Eigen::Vector3d(1, 2, 3));
  const std::string path = dir.file("scan.bin");
  write_kitti_bin(path, cloud);
  const std::string before = contents(path);
  {
    FileSizeLimit limit(100);
    cloud.points.assign(2000, Eigen::Vector3d(4, 5, 6));
    EXPECT_THROW(write_kitti_bin(path, cloud), IoError);
  }
  EXPECT_EQ(contents(path), before);
}

TEST(AtomicFile, RefusesToReplaceADirectory) {
  TempDir dir;
  fs::create_directories(dir.path() / "out.ply");
  const std::string message =
      testing::error_of<IoError>([&] { write_file_atomically(dir.file("out.ply"), "x"); });
  EXPECT_NE(message.find("is a directory"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_directory(dir.path() / "out.ply"));
}

TEST(RequireRegularFile, NamesWhatThePathIsInstead) {
  TempDir dir;
  const std::string fifo = dir.file("scan.bin");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(dir.path() / "000003.bin");
  auto message = [](const std::string& path) {
    return testing::error_of<IoError>([&] { require_regular_file(path, "scan"); });
  };
  EXPECT_NE(message(fifo).find("FIFO"), std::string::npos) << message(fifo);
  EXPECT_NE(message(dir.file("000003.bin")).find("is a directory"), std::string::npos);
  EXPECT_NE(message(dir.file("missing.bin")).find("no such file"), std::string::npos);
  EXPECT_NE(message(dir.file("000003.bin")).find("scan"), std::string::npos);
  EXPECT_EQ(message(dir.write("ok.bin", "")), "");
}

TEST(RequireRegularFile, ReadersRefuseAFifoInsteadOfBlocking) {
  TempDir dir;
  const std::string fifo = dir.file("cloud.xyz");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string message = testing::error_of<IoError>([&] { read_cloud(fifo); });
  EXPECT_NE(message.find("FIFO"), std::string::npos) << message;
}

TEST(RequireDistinctPaths, OutputEqualToAnInputOrAnotherOutputIsRefused) {
  TempDir dir;
  const std::string map = dir.write("map.topomap", "m");
  fs::create_symlink(map, dir.path() / "link.topomap");
  auto message = [](const std::vector<NamedPath>& in, const std::vector<NamedPath>& out) {
    return testing::error_of<std::invalid_argument>([&] { require_distinct_paths(in, out); });
  };
  const std::string same_as_input =
      message({{"map", map}}, {{"--svg", dir.path().string() + "/./map.topomap"}});
  EXPECT_NE(same_as_input.find("--svg"), std::string::npos) << same_as_input;
  EXPECT_NE(same_as_input.find("map"), std::string::npos) << same_as_input;
  EXPECT_NE(message({{"map", map}}, {{"--ply", dir.file("link.topomap")}}), "") << "through a symbolic link";
  const std::string two_outputs =
      message({{"map", map}}, {{"--svg", dir.file("x")}, {"--png", dir.file("x")}});
  EXPECT_NE(two_outputs.find("--svg and --png"), std::string::npos) << two_outputs;
  EXPECT_EQ(message({{"map", map}}, {{"--svg", dir.file("a.svg")}, {"--png", dir.file("a.png")}}), "");
}

}  // namespace
}  // namespace topomap::io
