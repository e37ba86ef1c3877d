// The program as a user runs it: simulate a sequence with a loop, build its map from the drifting
// odometry, and check what metrics.json reports against the ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "tests/support/svg_elements.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tools/e2e_data.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kTopomap = std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap";

int run(const std::string& args) {
  return std::system((kTopomap + " " + args + " >/dev/null 2>&1").c_str());
}

std::uintmax_t folder_bytes(const fs::path& folder) {
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) bytes += e.file_size();
  return bytes;
}

/// One lap of the built-in 606 m loop plus 93 frames of revisit: drift, then a loop closure. The sequence and
/// its map are made once per ctest run (e2e_data.hpp); the tests only read them.
class LoopSequence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new topomap::testing::TempDir();
    std::string error;
    root_ = topomap::e2e::prepared_folder({topomap::e2e::Part::map}, scratch_->path(), &error);
    ASSERT_FALSE(root_.empty()) << error;
  }
  static void TearDownTestSuite() { delete scratch_; }
  void SetUp() override {
    if (root_.empty()) GTEST_SKIP() << "the sequence or its map could not be made";
  }
  static std::string file(const std::string& name) { return (root_ / name).string(); }
  static nlohmann::json metrics() {
    std::ifstream in(file("out/metrics.json"));
    return nlohmann::json::parse(in);
  }
  static topomap::testing::TempDir* scratch_;
  static fs::path root_;
};
topomap::testing::TempDir* LoopSequence::scratch_ = nullptr;
fs::path LoopSequence::root_;

TEST_F(LoopSequence, WritesEveryOutput) {
  for (const char* name :
       {"map.topomap", "metrics.json", "config.yaml", "trajectory_odometry_kitti.txt",
        "trajectory_odometry_tum.txt", "trajectory_optimized_kitti.txt", "trajectory_optimized_tum.txt"}) {
    EXPECT_TRUE(fs::exists(file("out/") + name)) << name;
  }
  const nlohmann::json m = metrics();
  for (const char* key : {"frames", "keyframes", "polytopes", "loops", "seconds", "frames_per_second",
                          "ate_keyframes_odometry_m", "ate_keyframes_optimized_m", "gt_points_inside_before",
                          "gt_points_inside_after"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_EQ(m["frames"], 850);
  EXPECT_GT(m["keyframes"].get<int>(), 30);
  EXPECT_EQ(m["polytopes"], m["keyframes"]);
}

/// Mean position error over frames [first, last] of a KITTI trajectory against the ground truth, metres.
double mean_error(const std::string& estimate, const std::string& truth, std::size_t first,
                  std::size_t last) {
  std::ifstream e(estimate), t(truth);
  std::vector<double> a(12), b(12);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i <= last; ++i) {
    for (auto& v : a) e >> v;
    for (auto& v : b) t >> v;
    if (!e || !t) break;
    if (i < first) continue;
    sum += std::hypot(a[3] - b[3], a[7] - b[7], a[11] - b[11]);
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 1e9;
}

TEST_F(LoopSequence, LoopClosureReducesTrajectoryErrorAndPointsInside) {
  const nlohmann::json m = metrics();
  EXPECT_GE(m["loops"].get<int>(), 1);
  EXPECT_LT(m["ate_keyframes_optimized_m"].get<double>(), m["ate_keyframes_odometry_m"].get<double>());
  EXPECT_LT(m["ate_frames_optimized_m"].get<double>(), m["ate_frames_odometry_m"].get<double>());
  // Every loop is right, and the one revisit (frames 757-849 retrace frames 0-92) received one.
  EXPECT_EQ(m["loops_false"], 0);
  EXPECT_LT(m["loop_max_error_m"].get<double>(), 1.0);
  EXPECT_EQ(m["loop_truth"].size(), m["loops"].get<std::size_t>());
  EXPECT_EQ(m["revisit_segments"], 1);
  EXPECT_EQ(m["revisit_segments_closed"], 1);
  EXPECT_GT(m["peak_rss_mb"].get<double>(), 10.0);
  EXPECT_LE(m["gt_points_inside_after"].get<long>(), m["gt_points_inside_before"].get<long>());
  // On the revisit (frames 757-849 retrace frames 0-92) the loop pulls the drifted odometry back.
  const std::string truth = file("seq/poses.txt");
  const double odometry = mean_error(file("out/trajectory_odometry_kitti.txt"), truth, 757, 849);
  const double optimised = mean_error(file("out/trajectory_optimized_kitti.txt"), truth, 757, 849);
  EXPECT_GT(odometry, 1.0);  // the test means something only if the odometry has drifted
  EXPECT_LT(optimised, 0.4 * odometry) << "odometry " << odometry << " m, optimised " << optimised << " m";
}

TEST_F(LoopSequence, MapIsUnderOnePercentOfTheRawScans) {
  const auto raw = folder_bytes(file("seq/velodyne"));
  const auto map = fs::file_size(file("out/map.topomap"));
  EXPECT_LT(static_cast<double>(map), 0.01 * static_cast<double>(raw)) << map << " bytes vs " << raw;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_F(LoopSequence, SameInputGivesAByteIdenticalMap) {
  const topomap::testing::TempDir again;  // the prepared folder is shared by every test process: read only
  const std::string seq = file("seq");
  ASSERT_EQ(
      run("build " + seq + " --poses " + seq + "/poses_odometry.txt --out " + again.file("out") + " --quiet"),
      0);
  const std::string first = file_bytes(file("out/map.topomap"));
  EXPECT_FALSE(first.empty());
  EXPECT_TRUE(first == file_bytes(again.file("out/map.topomap")));
}

/// Runs the program and parses its standard output as one JSON object.
nlohmann::json run_json(const std::string& args) {
  FILE* pipe = popen((kTopomap + " " + args + " 2>/dev/null").c_str(), "r");
  std::string out;
  char buf[4096];
  while (pipe && std::fgets(buf, sizeof(buf), pipe)) out += buf;
  if (pipe) pclose(pipe);
  return nlohmann::json::parse(out, nullptr, false);
}

TEST_F(LoopSequence, QueriesAnswerOnTheBuiltMap) {
  const std::string map = file("out/map.topomap");
  const nlohmann::json info = run_json("query " + map + " info --json");
  ASSERT_FALSE(info.is_discarded());
  ASSERT_EQ(info["polytope_list"].size(), metrics()["polytopes"].get<std::size_t>());
  EXPECT_EQ(info["connected_components"], 1);
  // The first and the last polytope: a path through free space along the whole lap.
  const auto& first = info["polytope_list"].front()["interior"];
  const auto& last = info["polytope_list"].back()["interior"];
  const nlohmann::json inside = run_json("query " + map + " contains " + first[0].dump() + " " +
                                         first[1].dump() + " " + first[2].dump() + " --json");
  EXPECT_TRUE(inside["inside"].get<bool>());
  std::string ends;
  for (const auto* p : {&first, &last})
    for (int k = 0; k < 3; ++k) ends += " " + (*p)[k].dump();
  const nlohmann::json path = run_json("query " + map + " path" + ends + " --json");
  ASSERT_TRUE(path["found"].get<bool>()) << path.dump();
  EXPECT_EQ(path["waypoints"].size(), path["polytopes"].size() + 1);
  EXPECT_GT(path["length_m"].get<double>(), 10.0);
  const nlohmann::json outside = run_json("query " + map + " contains 1e5 1e5 0 --json");
  EXPECT_FALSE(outside["inside"].get<bool>());
}

TEST_F(LoopSequence, ExportWritesAMeshAndATopView) {
  const topomap::testing::TempDir views;  // the prepared folder is shared by every test process: read only
  const std::string map = file("out/map.topomap");
  ASSERT_EQ(run("export " + map + " --ply " + views.file("map.ply") + " --svg " + views.file("map.svg")), 0);
  const std::string ply = file_bytes(views.file("map.ply"));
  EXPECT_EQ(ply.rfind("ply", 0), 0u);
  EXPECT_NE(file_bytes(views.file("map.svg")).find("<svg"), std::string::npos);
}

// The map's sequence is still here: its poses.txt (camera poses, converted with its calib.txt) is the
// ground truth of the top view and of the error plot, whose RMSE is metrics.json's ATE.
TEST_F(LoopSequence, ExportDrawsTheSequencesGroundTruthAndPlotsTheErrorItsMetricsReport) {
  const topomap::testing::TempDir views;
  const std::string map = file("out/map.topomap"), log = views.file("export.log");
  ASSERT_EQ(std::system((kTopomap + " export " + map + " --svg " + views.file("top.svg") +
                         " --plot-trajectory " + views.file("error.svg") + " >" + log + " 2>&1")
                            .c_str()),
            0)
      << file_bytes(log);
  const nlohmann::json m = metrics();
  const auto top = topomap::testing::svg_elements(file_bytes(views.file("top.svg")));
  EXPECT_EQ(topomap::testing::of_class(top, "ground-truth").size(), 3u) << "before, after and overlay";
  EXPECT_EQ(topomap::testing::of_class(top, "loop-edge").size(), 3 * m["loop_keyframes"].size());
  const auto plot = topomap::testing::svg_elements(file_bytes(views.file("error.svg")));
  const auto series = topomap::testing::of_class(plot, "series");
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(topomap::testing::point_count(series[0].attribute("points")), m["keyframes"].get<std::size_t>());
  const std::string said = file_bytes(log);
  double odometry = 0, optimised = 0;
  const std::size_t at = said.find("RMSE ");
  ASSERT_NE(at, std::string::npos) << said;
  ASSERT_EQ(std::sscanf(said.c_str() + at, "RMSE %lf m odometry, %lf m optimised", &odometry, &optimised), 2)
      << said;
  EXPECT_NEAR(odometry, m["ate_keyframes_odometry_m"].get<double>(),
              1e-5 * m["ate_keyframes_odometry_m"].get<double>());
  EXPECT_NEAR(optimised, m["ate_keyframes_optimized_m"].get<double>(),
              1e-5 * m["ate_keyframes_optimized_m"].get<double>());
  EXPECT_NE(said.find("converted to lidar poses with calib.txt"), std::string::npos) << said;
}

TEST(EndToEnd, BadInputFailsWithoutOutput) {
  topomap::testing::TempDir dir;
  fs::create_directories(dir.path() / "seq" / "velodyne");
  dir.write("seq/velodyne/000000.bin", std::string(17, '\0'));
  EXPECT_NE(run("build " + dir.file("seq") + " --out " + dir.file("out")), 0);
  EXPECT_FALSE(fs::exists(dir.file("out/map.topomap")));
}

}  // namespace
