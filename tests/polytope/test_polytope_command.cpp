// `topomap polytope` as the issue specifies: reads a cloud, prints the JSON keys, reports errors clearly.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const std::string kProgram = std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap";

/// A scratch folder of this test process: ctest runs each test of this program as its own process, two at
/// a time, so fixed names in the shared temp folder made one test read another's output.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("topomap_polytope_test_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};
fs::path scratch() {
  static const Scratch folder;
  return folder.dir;
}

/// Runs the command; returns its exit code and what it printed on stdout and stderr.
int run(const std::string& args, std::string& out, std::string& err) {
  const fs::path dir = scratch();
  const fs::path out_file = dir / "topomap_polytope_test.out", err_file = dir / "topomap_polytope_test.err";
  const int status = std::system(
      (kProgram + " polytope " + args + " > " + out_file.string() + " 2> " + err_file.string()).c_str());
  std::ostringstream o, e;
  o << std::ifstream(out_file).rdbuf();
  e << std::ifstream(err_file).rdbuf();
  out = o.str();
  err = e.str();
  return WEXITSTATUS(status);
}

fs::path write_cloud(const std::string& name, bool point_at_query) {
  const fs::path path = scratch() / name;
  std::ofstream file(path);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-9.0, 9.0);
  for (int i = 0; i < 2000; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z > 4.0) file << x << ' ' << y << ' ' << z << '\n';
  }
  if (point_at_query) file << "1 2 0.5\n";
  return path;
}

TEST(PolytopeCommand, JsonHasTheIssuesKeysAndNothingInside) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path cloud = write_cloud("topomap_polytope_test.xyz", false);
  const fs::path ply = scratch() / "topomap_polytope_test.ply";
  std::string out, err;
  ASSERT_EQ(
      run("--cloud " + cloud.string() + " --repeat 3 --margin 0.1 --json --ply " + ply.string(), out, err), 0)
      << err;
  const nlohmann::json r = nlohmann::json::parse(out);
  for (const char* key : {"volume", "planes", "points_inside", "query_inside", "median_ms"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_EQ(r["radius_factor"].get<double>(), 1.5);  // the defaults the polytope was made with
  EXPECT_EQ(r["star_cells"].get<int>(), 0) << "a small cloud: every point";
  EXPECT_TRUE(r["relax"].get<bool>()) << "relaxed by default";
  EXPECT_TRUE(r["split"].get<bool>()) << "split by default";
  std::string unsplit_out;
  ASSERT_EQ(run("--cloud " + cloud.string() + " --margin 0.1 --no-split --json", unsplit_out, err), 0) << err;
  const nlohmann::json unsplit = nlohmann::json::parse(unsplit_out);
  EXPECT_FALSE(unsplit["split"].get<bool>());
  EXPECT_EQ(unsplit["split_planes"].get<int>(), 0);
  EXPECT_EQ(unsplit["points_inside"].get<int>(), 0);
  std::string pushed_out;
  ASSERT_EQ(run("--cloud " + cloud.string() + " --margin 0.1 --no-relax --json", pushed_out, err), 0) << err;
  const nlohmann::json pushed = nlohmann::json::parse(pushed_out);
  EXPECT_FALSE(pushed["relax"].get<bool>());
  EXPECT_EQ(pushed["relaxed_planes"].get<int>(), 0);
  EXPECT_EQ(pushed["points_inside"].get<int>(), 0);
  EXPECT_GE(r["volume"].get<double>(), pushed["volume"].get<double>() * (1.0 - 1e-9));
  EXPECT_GT(r["volume"].get<double>(), 4.0 / 3.0 * 3.14159 * 8.0 * 0.5);
  EXPECT_EQ(r["points_inside"].get<int>(), 0);
  EXPECT_TRUE(r["query_inside"].get<bool>());
  EXPECT_GE(r["planes"].get<int>(), 4);
  std::ifstream ply_file(ply);
  std::string magic;
  ply_file >> magic;
  EXPECT_EQ(magic, "ply");
}

// Issue 13: one polytope from one cloud is usable by a planner directly: the JSON carries its halfspaces
// (the planner schema's keys), and they are checked here against the cloud itself and against the vertices.
TEST(PolytopeCommand, JsonHalfspacesArePointFreeAndBoundTheVertices) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path cloud = write_cloud("topomap_polytope_test_halfspaces.xyz", false);
  std::string out, err;
  ASSERT_EQ(run("--cloud " + cloud.string() + " --json", out, err), 0) << err;
  const nlohmann::json p = nlohmann::json::parse(out)["polytope"];
  const auto& normals = p["halfspaces"]["normals"];
  const auto& offsets = p["halfspaces"]["offsets"];
  ASSERT_EQ(normals.size(), offsets.size());
  ASSERT_GE(normals.size(), 4u);
  ASSERT_EQ(p["faces"].size(), normals.size());
  auto slack = [&](double x, double y, double z) {  // min over planes of b - n.x, metres
    double s = 1e300;
    for (std::size_t k = 0; k < normals.size(); ++k) {
      const auto& n = normals[k];
      s = std::min(s, offsets[k].get<double>() -
                          (n[0].get<double>() * x + n[1].get<double>() * y + n[2].get<double>() * z));
    }
    return s;
  };
  std::ifstream in(cloud);
  double x = 0, y = 0, z = 0;
  std::size_t points = 0;
  while (in >> x >> y >> z) {
    EXPECT_LE(slack(x, y, z), 1e-9) << "point " << points << " is strictly inside";
    ++points;
  }
  EXPECT_GT(points, 1000u);
  for (const auto& v : p["vertices"]) EXPECT_GE(slack(v[0], v[1], v[2]), -1e-7);
  const auto& c = p["interior"];
  EXPECT_NEAR(slack(c[0], c[1], c[2]), p["depth_m"].get<double>(), 1e-9);
  EXPECT_GT(p["volume_m3"].get<double>(), 0.0);
}

TEST(PolytopeCommand, PointAtTheQueryIsAnErrorThatSaysHowClose) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path cloud = write_cloud("topomap_polytope_test_at_query.xyz", true);
  std::string out, err;
  EXPECT_EQ(run("--cloud " + cloud.string() + " --query 1 2 0.5", out, err), 1);
  EXPECT_NE(err.find("0 m from the query"), std::string::npos) << err;
  EXPECT_EQ(run("--cloud " + cloud.string() + " --mode huge", out, err), 1);
  EXPECT_NE(err.find("--mode must be paper or large"), std::string::npos) << err;
}

/// Seconds the command took, with its exit code, output and errors: every case here must end within 10 s.
int timed_run(const std::string& args, std::string& out, std::string& err) {
  const auto start = std::chrono::steady_clock::now();
  const int code = run(args, out, err);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0) << args;
  return code;
}

// Issue 12: --radius-factor 1e200 segfaulted inside qhull, --box-samples 100000 ran out of memory, NaN was
// taken for a margin, a range, a query. Each is refused before the cloud is read, naming the option and its
// range; exit 105 is CLI11's validation error (a parse error, not a crash, never 0).
TEST(PolytopeCommand, NumericOptionsOutsideTheirRangeAreRefusedNamingThem) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path cloud = write_cloud("topomap_polytope_test_options.xyz", false);
  const std::pair<const char*, const char*> cases[] = {
      {"--radius-factor 1e200", "--radius-factor: '1e200' is outside [0.5, 1000]"},
      {"--radius-factor nan", "--radius-factor: 'nan' is not a finite number"},
      {"--radius-factor inf", "--radius-factor: 'inf' is not a finite number"},
      {"--box-samples 100000", "--box-samples: '100000' is outside [0, 64]"},
      {"--star-cells 300", "--star-cells: '300' is outside [0, 256]"},
      {"--star-cells -2", "--star-cells: '-2' is outside [0, 256]"},
      {"--margin nan", "--margin: 'nan' is not a finite number"},
      {"--margin -1", "--margin: '-1' is outside [0, 1e+06] m"},
      {"--min-range nan", "--min-range: 'nan' is not a finite number"},
      {"--query 0 0 nan", "--query: 'nan' is not a finite number"},
      {"--box -10 -10 -10 10 10 inf", "--box: 'inf' is not a finite number"},
      {"--repeat 0", "--repeat: '0' is outside [1, 1000]"},
      {"--min-points nan", "--min-points: 'nan' is not a finite number"},
      {"--min-coverage 1.5", "--min-coverage: '1.5' is outside [0, 1]"},
  };
  for (const auto& [option, message] : cases) {
    std::string out, err;
    EXPECT_NE(timed_run("--cloud " + cloud.string() + " " + option, out, err), 0) << option;
    EXPECT_NE(err.find(message), std::string::npos) << option << ": " << err;
    EXPECT_EQ(out, "") << option;
  }
  // 0.5 passes the command line's closed range and is refused by the library's open one, by name.
  std::string out, err;
  EXPECT_EQ(timed_run("--cloud " + cloud.string() + " --radius-factor 0.5", out, err), 1);
  EXPECT_NE(err.find("radius_factor = 0.5 is outside its valid range (0.5, 1000]"), std::string::npos) << err;
  // Inverted box bounds: the library names the axis.
  EXPECT_EQ(timed_run("--cloud " + cloud.string() + " --box -10 -10 10 10 10 -10", out, err), 1);
  EXPECT_NE(err.find("empty box: box.min.z"), std::string::npos) << err;
  // The limits themselves work.
  EXPECT_EQ(
      timed_run("--cloud " + cloud.string() + " --radius-factor 1000 --box-samples 64 --json", out, err), 0)
      << err;
  EXPECT_EQ(nlohmann::json::parse(out)["points_inside"].get<int>(), 0);
  EXPECT_EQ(timed_run("--cloud " + cloud.string() + " --star-cells 256 --json", out, err), 0) << err;
  EXPECT_EQ(nlohmann::json::parse(out)["points_inside"].get<int>(), 0);
}

// Issue 12: a cloud that observed nothing gave a box-sized "free" polytope. Empty, all NaN, a .bin of zeros,
// every point within the near range, a query far from the points: each an error naming the file and what it
// held.
TEST(PolytopeCommand, CloudThatObservedTooLittleIsAnErrorNamingTheFile) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path dir = scratch();
  const fs::path empty = dir / "topomap_polytope_empty.xyz", nans = dir / "topomap_polytope_nan.xyz",
                 zeros = dir / "topomap_polytope_zeros.bin", near = dir / "topomap_polytope_near.xyz";
  std::ofstream(empty) << "# nothing\n";
  {
    std::ofstream f(nans);
    for (int i = 0; i < 3000; ++i) f << "nan nan nan\n";
  }
  {
    std::ofstream f(zeros, std::ios::binary);
    const std::string record(16 * 5000, '\0');
    f << record;
  }
  {
    std::ofstream f(near);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-0.02, 0.02);
    for (int i = 0; i < 3000; ++i) f << u(rng) << ' ' << u(rng) << ' ' << u(rng) << '\n';
  }
  const std::pair<fs::path, const char*> cases[] = {
      {empty, "0 finite points"},
      {nans, "0 finite points (3000 non-finite dropped)"},
      {zeros, "0 points farther than 0.05 m"},
      {near, "0 points farther than 0.05 m"},
  };
  for (const auto& [file, found] : cases) {
    std::string out, err;
    EXPECT_EQ(timed_run("--cloud " + file.string() + " --json", out, err), 1) << file;
    EXPECT_NE(err.find(file.string() + ": too little observed around the query"), std::string::npos) << err;
    EXPECT_NE(err.find(found), std::string::npos) << err;
    EXPECT_EQ(out, "") << file;
  }
  // A good cloud seen from a query beyond its points: too few azimuth sectors; --min-coverage 0 accepts it
  // (and the box then bounds the polytope where nothing was measured, as asked).
  const fs::path cloud = write_cloud("topomap_polytope_test_observed.xyz", false);
  std::string out, err;
  EXPECT_EQ(
      timed_run("--cloud " + cloud.string() + " --query 9.5 9.5 0 --box -10 -10 -10 30 30 10", out, err), 1);
  EXPECT_NE(err.find("azimuth sectors"), std::string::npos) << err;
  EXPECT_EQ(timed_run("--cloud " + cloud.string() +
                          " --query 9.5 9.5 0 --box -10 -10 -10 30 30 10 "
                          "--min-coverage 0 --json",
                      out, err),
            0)
      << err;
  EXPECT_EQ(timed_run("--cloud " + cloud.string() + " --min-points 100000", out, err), 1);
  EXPECT_NE(err.find("(at least 100000 needed)"), std::string::npos) << err;
}

// Issue 12: 0 non-finite points were printed when 3 lines were NaN. The count is the reader's.
TEST(PolytopeCommand, NonFiniteCountIsTheReadersCount) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path cloud = write_cloud("topomap_polytope_test_nonfinite.xyz", false);
  std::ofstream(cloud, std::ios::app) << "nan 1 1\n1 inf 1\nnan nan nan\n";
  std::string out, err;
  ASSERT_EQ(timed_run("--cloud " + cloud.string() + " --json", out, err), 0) << err;
  EXPECT_EQ(nlohmann::json::parse(out)["dropped_nonfinite"].get<int>(), 3);
  ASSERT_EQ(timed_run("--cloud " + cloud.string(), out, err), 0) << err;
  EXPECT_NE(out.find(", 3 non-finite)"), std::string::npos) << out;
}

// --ply goes through the atomic writer; the input cloud as output is refused before anything is written.
TEST(PolytopeCommand, PlyOverTheCloudIsRefusedAndTheCloudKept) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path cloud = write_cloud("topomap_polytope_test_same.xyz", false);
  std::ostringstream before;
  before << std::ifstream(cloud).rdbuf();
  std::string out, err;
  EXPECT_EQ(timed_run("--cloud " + cloud.string() + " --ply " + cloud.string(), out, err), 1);
  EXPECT_NE(err.find("same file as the --cloud"), std::string::npos) << err;
  std::ostringstream after;
  after << std::ifstream(cloud).rdbuf();
  EXPECT_EQ(after.str(), before.str());
  // A folder that does not exist: an error naming the file, and nothing half-written left behind.
  const fs::path bad = fs::temp_directory_path() / "topomap_no_such_dir" / "p.ply";
  EXPECT_EQ(timed_run("--cloud " + cloud.string() + " --ply " + bad.string(), out, err), 1);
  EXPECT_NE(err.find(bad.string()), std::string::npos) << err;
}

}  // namespace
