// mapping::MapBuilder: frames from a KITTI folder, pushed one at a time, or queued by another thread make
// the same map; progress is reported; a stop ends the run with the frames processed; a source that
// observed nothing is an error that says so.
#include "mapping/pipeline/map_builder.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "io/cloud_file.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/pipeline/build_sequence.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::mapping {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kFrames = 40;
constexpr double kStepM = 0.5;  // sensor advance per frame along x, metres

/// The walls of a corridor 8 m wide along x (y = +-4 m), closed at x = -10 m and x = 40 m, every 0.25 m.
std::vector<Eigen::Vector3d> corridor() {
  std::vector<Eigen::Vector3d> points;
  for (double z = -1.5; z <= 2.0; z += 0.25) {
    for (double x = -10.0; x <= 40.0; x += 0.25) {
      points.emplace_back(x, -4.0, z);
      points.emplace_back(x, 4.0, z);
    }
    for (double y = -4.0; y <= 4.0; y += 0.25) {
      points.emplace_back(-10.0, y, z);
      points.emplace_back(40.0, y, z);
    }
  }
  return points;
}

/// A KITTI folder: frame i at x = kStepM i (identity rotation), its scan the corridor within 30 m, and
/// poses.txt (no calib.txt: lidar poses). `empty`: every scan file is empty (nothing observed).
void write_corridor_sequence(const fs::path& dir, bool empty = false) {
  fs::create_directories(dir / "velodyne");
  const std::vector<Eigen::Vector3d> world = corridor();
  std::ofstream poses(dir / "poses.txt");
  for (std::size_t i = 0; i < kFrames; ++i) {
    const Eigen::Vector3d position(kStepM * static_cast<double>(i), 0.0, 0.0);
    io::PointCloud scan;
    for (const auto& p : world)
      if (!empty && (p - position).norm() < 30.0) scan.points.push_back(p - position);
    io::write_kitti_bin(io::scan_path(dir.string(), i), scan);
    poses << "1 0 0 " << position.x() << " 0 1 0 0 0 0 1 0\n";
  }
}

MappingConfig test_config() {
  MappingConfig config;
  config.loop_closure = false;  // a straight corridor: nothing to close, and faster
  return config;
}

/// The bytes of the map file of `map`: equal bytes, equal maps (keyframes, points, polytopes, edges).
std::string map_bytes(const TopoMap& map, const testing::TempDir& dir, const std::string& name) {
  save_map(dir.file(name), map);
  std::ifstream in(dir.file(name), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class MapBuilderTest : public ::testing::Test {
 protected:
  void SetUp() override { write_corridor_sequence(dir_.path() / "seq"); }
  std::string sequence_dir() const { return dir_.file("seq"); }
  testing::TempDir dir_;
};

TEST_F(MapBuilderTest, PushedAndQueuedFramesMakeTheMapOfTheKittiSource) {
  const io::KittiSequence sequence(sequence_dir());
  std::vector<BuildProgress> reports;
  BuildCallbacks callbacks;
  callbacks.progress = [&reports](const BuildProgress& p) { reports.push_back(p); };
  MapBuilder from_folder(test_config(), callbacks);
  KittiFrameSource source(sequence);
  const FrameRun& run = from_folder.run(source);
  from_folder.finish();
  EXPECT_EQ(run.frames.size(), kFrames);
  EXPECT_FALSE(run.interrupted);
  ASSERT_GE(from_folder.map().polytopes.size(), 3u) << "20 m of corridor make several polytopes";

  // The progress callback: once per frame, then once finished, counting up to the total.
  ASSERT_EQ(reports.size(), kFrames + 1);
  for (std::size_t k = 0; k < kFrames; ++k) {
    EXPECT_EQ(reports[k].frames_done, k + 1);
    EXPECT_EQ(reports[k].frames_total, kFrames);
    EXPECT_FALSE(reports[k].finished);
    if (k > 0) {
      EXPECT_GE(reports[k].elapsed_s, reports[k - 1].elapsed_s);
    }
  }
  EXPECT_TRUE(reports.back().finished);
  EXPECT_EQ(reports.back().keyframes, from_folder.map().keyframes.size());

  MapBuilder pushed(test_config());
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    io::Frame frame = sequence.read(i);
    frame.index = i;
    EXPECT_TRUE(pushed.add_frame(std::move(frame))) << "frame " << i;
    // Between frames the map can be queried: it grows, never shrinks.
    EXPECT_LE(pushed.map().polytopes.size(), from_folder.map().polytopes.size());
  }
  pushed.finish();

  MapBuilder queued(test_config());
  FrameQueue queue;
  std::thread sensor([&] {
    for (std::size_t i = 0; i < sequence.size(); ++i) queue.push(sequence.read(i));
    queue.close();
  });
  queued.run(queue);
  sensor.join();
  queued.finish();

  const std::string expected = map_bytes(from_folder.map(), dir_, "folder.topomap");
  EXPECT_TRUE(map_bytes(pushed.map(), dir_, "pushed.topomap") == expected) << "pushed frames, another map";
  EXPECT_TRUE(map_bytes(queued.map(), dir_, "queued.topomap") == expected) << "queued frames, another map";
  EXPECT_EQ(queued.frames().frames, run.frames);
}

TEST_F(MapBuilderTest, AStopEndsTheRunWithTheFramesProcessed) {
  const io::KittiSequence sequence(sequence_dir());
  constexpr std::size_t kStopAfter = 7;
  MapBuilder* self = nullptr;
  BuildCallbacks callbacks;
  callbacks.progress = [&self](const BuildProgress& p) {
    if (!p.finished && p.frames_used == kStopAfter) self->request_stop();
  };
  MapBuilder builder(test_config(), callbacks);
  self = &builder;
  KittiFrameSource source(sequence);
  const FrameRun& run = builder.run(source);
  EXPECT_TRUE(run.interrupted);
  ASSERT_EQ(run.frames.size(), kStopAfter);
  for (std::size_t k = 0; k < kStopAfter; ++k) EXPECT_EQ(run.frames[k], k);
  EXPECT_TRUE(builder.stop_requested());
  builder.finish();
  EXPECT_GE(builder.map().keyframes.size(), 1u);
}

TEST_F(MapBuilderTest, AStopFromAnotherThreadWakesARunWaitingForFrames) {
  const io::KittiSequence sequence(sequence_dir());
  std::atomic<std::size_t> used{0};  // written by the run's thread, read here
  BuildCallbacks callbacks;
  callbacks.progress = [&used](const BuildProgress& p) { used = p.frames_used; };
  MapBuilder builder(test_config(), callbacks);
  FrameQueue queue;
  for (std::size_t i = 0; i < 3; ++i) queue.push(sequence.read(i));
  std::atomic<bool> returned{false};
  std::thread runner([&] {
    builder.run(queue);  // blocks after 3 frames: the queue is neither closed nor given more
    returned = true;
  });
  while (used < 3 && !returned) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  builder.request_stop();
  runner.join();
  EXPECT_TRUE(returned);
  EXPECT_EQ(builder.frames().frames.size(), 3u);
  EXPECT_TRUE(builder.frames().interrupted) << "a live source stopped may have had more frames";
}

TEST(MapBuilder, ASourceThatObservedNothingIsAClearErrorAndWritesNothing) {
  testing::TempDir dir;
  write_corridor_sequence(dir.path() / "seq", /*empty=*/true);
  SequenceBuild request;
  request.sequence = dir.file("seq");
  request.out = dir.file("out");
  request.config = test_config();
  try {
    build_sequence(request);
    FAIL() << "a sequence of empty scans made a map";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no polytope was made from " + request.sequence + ": 0 frames used, 0 unreadable, " +
                        std::to_string(kFrames) + " observed too little"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("first: frame 0 (" + io::scan_path(request.sequence, 0) + "): observed too little"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("Nothing was written"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "map.topomap"));
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "metrics.json"));
}

TEST(MapBuilder, AnEmptyOrOutOfRangeFolderRangeIsRefused) {
  testing::TempDir dir;
  write_corridor_sequence(dir.path() / "seq", /*empty=*/true);
  const io::KittiSequence sequence(dir.file("seq"));
  EXPECT_THROW(KittiFrameSource(sequence, 5, 4), std::invalid_argument);
  EXPECT_THROW(KittiFrameSource(sequence, 0, kFrames), std::invalid_argument);
}

}  // namespace
}  // namespace topomap::mapping
