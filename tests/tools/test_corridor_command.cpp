// `topomap corridor` as a user runs it: the --json keys the issue lists, the --out document read back and
// checked against the cloud, and bad paths refused (exit 1) naming the file's line and the waypoint, with
// nothing written.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mapping/mapfile/map_file.hpp"
#include "tests/support/synthetic_map.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tools/cli_run.hpp"

namespace {

using topomap::testing::CliRun;
using topomap::testing::TempDir;

/// Points every 0.1 m on a vertical wall (x0, y0)-(x1, y1), z in [0, 2].
void wall(std::ostringstream& out, double x0, double y0, double x1, double y1,
          std::vector<Eigen::Vector3d>& p) {
  const int n = static_cast<int>(std::round(std::hypot(x1 - x0, y1 - y0) / 0.1));
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k <= 20; ++k) {
      const double t = static_cast<double>(i) / n;
      p.emplace_back(x0 + t * (x1 - x0), y0 + t * (y1 - y0), 0.1 * k);
      out << p.back().x() << ' ' << p.back().y() << ' ' << p.back().z() << '\n';
    }
}

class CorridorCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ostringstream out;
    out.precision(17);
    wall(out, 0, -1, 7, -1, points);  // an L-shaped hallway, 2 m wide, bending at x = 5..7
    wall(out, 7, -1, 7, 6, points);
    wall(out, 0, 1, 5, 1, points);
    wall(out, 5, 1, 5, 6, points);
    wall(out, 0, -1, 0, 1, points);
    wall(out, 5, 6, 7, 6, points);
    cloud = dir.write("hallway.xyz", out.str());
  }
  CliRun corridor(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"corridor", "--cloud", cloud};
    all.insert(all.end(), args.begin(), args.end());
    std::filesystem::create_directories(dir.path() / "scratch");
    return topomap::testing::run_topomap(all, dir.path() / "scratch");
  }

  TempDir dir;
  std::string cloud;
  std::vector<Eigen::Vector3d> points;
};

TEST_F(CorridorCommand, JsonHasTheIssuesKeysAndOutReadsBack) {
  const std::string path = dir.write("path.txt", "# start, bend, end\n0.5 0 1\n6 0 1\n\n6 5.5 1\n");
  const std::string out = dir.file("corridor.json"), ply = dir.file("corridor.ply");
  const CliRun run = corridor({"--path", path, "--margin", "0.2", "--json", "--out", out, "--ply", ply});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  for (const char* key : {"polytopes", "planes", "median_ms", "path_covered", "min_overlap_depth_m",
                          "points_inside", "volume_m3"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_GE(r["polytopes"].get<int>(), 2);
  EXPECT_TRUE(r["path_covered"].get<bool>());
  EXPECT_GT(r["min_overlap_depth_m"].get<double>(), 0.0);
  EXPECT_EQ(r["points_inside"].get<int>(), 0);
  EXPECT_GT(r["volume_m3"].get<double>(), 0.0);
  EXPECT_EQ(r["star_cells"].get<int>(), 12) << "the default is reported";
  EXPECT_NE(topomap::testing::read_all(ply).find("element face"), std::string::npos);
  // Where the time went: the corridor's own stages, and polytope::generate's under the names that
  // `topomap polytope --json` gives them.
  const nlohmann::json& stages = r["stage_ms"];
  for (const char* key :
       {"index", "crop", "generate", "generate_stages", "shrink", "overlap", "check", "total"})
    EXPECT_TRUE(stages.contains(key)) << key;
  EXPECT_GT(stages["generate_stages"].value("relax", 0.0), 0.0) << "the corridor relaxes its polytopes";
  for (const char* key :
       {"crop", "flip", "hull", "convexify", "reduce_verify_repair", "relax", "enlarge", "finish", "total"})
    EXPECT_GE(stages["generate_stages"].value(key, -1.0), 0.0) << key;

  const nlohmann::json doc = nlohmann::json::parse(topomap::testing::read_all(out));
  EXPECT_EQ(doc["schema"], "topomap-corridor");
  EXPECT_EQ(doc["schema_version"], 1);
  const nlohmann::json& polytopes = doc["polytopes"];
  ASSERT_EQ(polytopes.size(), r["polytopes"].get<std::size_t>());
  std::size_t planes = 0, inside = 0;
  double volume = 0.0;
  for (std::size_t k = 0; k < polytopes.size(); ++k) {
    const nlohmann::json& p = polytopes[k];
    const auto rows = p["halfspaces"].get<std::vector<std::vector<double>>>();
    planes += rows.size();
    volume += p["volume_m3"].get<double>();
    const auto slack = [&rows](const std::vector<double>& x) {  // max of n.x - d over the rows
      double worst = -1e300;
      for (const auto& h : rows) worst = std::max(worst, h[0] * x[0] + h[1] * x[1] + h[2] * x[2] - h[3]);
      return worst;
    };
    for (const auto& h : rows) {
      ASSERT_EQ(h.size(), 4u);
      EXPECT_NEAR(std::hypot(h[0], h[1], h[2]), 1.0, 1e-12) << "unit normals";
    }
    for (const auto& v : p["vertices"]) EXPECT_LE(slack(v.get<std::vector<double>>()), 1e-9);
    EXPECT_LT(slack(p["seed"].get<std::vector<double>>()), 0.0) << "the seed is inside its polytope";
    if (k + 1 < polytopes.size()) {
      const auto point = p["overlap_with_next"]["point"].get<std::vector<double>>();
      EXPECT_LT(slack(point), 0.0);
      EXPECT_GT(p["overlap_with_next"]["depth_m"].get<double>(), 0.0);
    } else {
      EXPECT_TRUE(p["overlap_with_next"].is_null());
    }
    // Read back at full precision, no point of the cloud is strictly inside (the margin itself is checked
    // in tests/polytope/test_corridor.cpp).
    for (const auto& x : points) inside += slack({x.x(), x.y(), x.z()}) < -1e-9 ? 1 : 0;
  }
  EXPECT_EQ(inside, 0u);
  EXPECT_EQ(planes, r["planes"].get<std::size_t>());
  EXPECT_NEAR(volume, r["volume_m3"].get<double>(), 1e-6);
}

TEST_F(CorridorCommand, BadPathsExitOneNamingTheLineAndWaypointAndWriteNothing) {
  struct Bad {
    std::string text, expected;
  };
  const std::vector<Bad> bad = {
      {"", "the path is empty"},
      {"# only a comment\n0.5 0 1\n", "path.txt:2: corridor: the path is the single waypoint 0 (0.5, 0, 1)"},
      {"0.5 0 1\n\n3 0.85 1\n6 0 1\n",
       "path.txt:3: corridor: waypoint 1 (3, 0.85, 1) is 0.15 m from the point"},
      {"0.5 0 1\n6 0 1\n6 3 2.5\n",
       "path.txt:3: corridor: waypoint 2 (6, 3, 2.5) is outside the cloud's extent"},
      {"0.5 0 1\n6 5.5 1\n", "path.txt:1: corridor: the path between waypoint 0 (0.5, 0, 1) and waypoint 1"},
      {"0.5 0 1\n6 x 1\n", "path.txt:2:"},
      {"0.5 0 1\n6 0\n", "path.txt:2:"},
      {"0.5 0 1\nnan 0 1\n", "path.txt:2:"},
  };
  const std::string out = dir.write("corridor.json", "previous\n");
  for (const Bad& b : bad) {
    const std::string path = dir.write("path.txt", b.text);
    const CliRun run = corridor({"--path", path, "--margin", "0.3", "--json", "--out", out});
    EXPECT_EQ(run.exit_code, 1) << b.text << run.err;
    EXPECT_EQ(run.signal, 0);
    EXPECT_NE(run.err.find("topomap corridor: error: "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(b.expected), std::string::npos)
        << "expected '" << b.expected << "' in " << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_EQ(topomap::testing::read_all(out), "previous\n") << "the previous --out file is unchanged";
  }
}

TEST_F(CorridorCommand, OutOfRangeOptionsAreRefused) {
  const std::string path = dir.write("path.txt", "0.5 0 1\n6 0 1\n");
  for (const std::vector<std::string>& extra :
       std::vector<std::vector<std::string>>{{"--margin", "nan"},
                                             {"--margin", "-1"},
                                             {"--box-half", "0", "2", "1"},
                                             {"--mode", "huge"},
                                             {"--star-cells", "257"},
                                             {"--star-cells", "-1"}}) {
    std::vector<std::string> args = {"--path", path};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun run = corridor(args);
    EXPECT_NE(run.exit_code, 0) << extra[0] << " " << extra[1];
    EXPECT_EQ(run.signal, 0);
    EXPECT_FALSE(run.err.empty());
  }
}

TEST(QueryCorridor, ChainOfTheFreePathWithHalfspacesAndOverlapPoints) {
  TempDir dir;
  topomap::mapping::SyntheticMapOptions options;
  options.columns = 4;
  options.ray_planes = 6;
  const topomap::mapping::TopoMap map = topomap::mapping::make_synthetic_map(options);
  const std::string file = dir.file("map.topomap");
  topomap::mapping::save_map(file, map);
  const Eigen::Vector3d from = map.polytopes.front().interior_world, to = map.polytopes.back().interior_world;
  std::filesystem::create_directories(dir.path() / "scratch");
  std::vector<std::string> args = {"query", file, "corridor"};
  for (const Eigen::Vector3d& p : {from, to})
    for (int a = 0; a < 3; ++a) {
      std::ostringstream text;
      text.precision(17);
      text << p[a];
      args.push_back(text.str());
    }
  args.push_back("--json");
  const CliRun run = topomap::testing::run_topomap(args, dir.path() / "scratch");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["schema"], "topomap-corridor");
  EXPECT_EQ(r["document"], "corridor");
  ASSERT_TRUE(r["found"].get<bool>());
  const auto ids = r["polytope_ids"].get<std::vector<std::size_t>>();
  ASSERT_GE(ids.size(), 2u);
  ASSERT_EQ(r["polytopes"].size(), ids.size());
  EXPECT_TRUE(map.polytopes[ids.front()].contains(from, 1e-9)) << "the chain starts where the path does";
  EXPECT_TRUE(map.polytopes[ids.back()].contains(to, 1e-9));
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto& m = map.polytopes[ids[k]];
    const auto rows = r["polytopes"][k]["halfspaces"].get<std::vector<std::vector<double>>>();
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(m.A_world.rows()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      EXPECT_EQ(rows[i],
                (std::vector<double>{m.A_world(e, 0), m.A_world(e, 1), m.A_world(e, 2), m.b_world(e)}))
          << "polytope " << ids[k] << " row " << i << " as in the binary map";
    }
    const nlohmann::json& next = r["polytopes"][k]["overlap_with_next"];
    if (k + 1 == ids.size()) {
      EXPECT_TRUE(next.is_null());
      continue;
    }
    const auto x = next["point"].get<std::vector<double>>();
    const Eigen::Vector3d point(x[0], x[1], x[2]);
    EXPECT_GT(next["depth_m"].get<double>(), 0.0);
    EXPECT_TRUE(m.contains(point, 1e-9) && map.polytopes[ids[k + 1]].contains(point, 1e-9))
        << "the overlap point is in polytopes " << ids[k] << " and " << ids[k + 1];
  }
}

}  // namespace
