// What the program says about itself (`--version`, no arguments) and `topomap view` without a browser:
// the page carries the map's data and nothing from the network, and bad input is refused naming it.
// The page in a real browser is tested by tests/viewer/ (ctest viewer_browser).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "mapping/mapfile/map_file.hpp"
#include "tests/support/synthetic_map.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tools/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using topomap::testing::CliRun;
using topomap::testing::read_all;

class CliBasics : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap"))
      GTEST_SKIP() << "no build/bin/topomap (build the topomap target)";
  }
  CliRun run(const std::vector<std::string>& args) const {
    return topomap::testing::run_topomap(args, scratch.path());
  }
  /// A small synthetic map (6 keyframes and polytopes, odometry drifting in yaw) saved as map.topomap.
  std::string make_map() const {
    topomap::mapping::SyntheticMapOptions options;
    options.columns = 3;
    options.rows = 2;
    options.ray_planes = 8;
    options.drift_yaw_rad = 0.02;
    const std::string path = file("map.topomap");
    topomap::mapping::save_map(path, topomap::mapping::make_synthetic_map(options));
    return path;
  }
  std::string file(const std::string& name) const { return (dir.path() / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(file(name)) << text; }
  /// The run failed with exit code 1 and its message names each of `named`.
  static void expect_refused(const CliRun& r, const std::vector<std::string>& named) {
    EXPECT_EQ(r.exit_code, 1) << r.command << "\n" << r.out << r.err;
    EXPECT_EQ(r.signal, 0) << r.command;
    for (const std::string& name : named)
      EXPECT_NE(r.err.find(name), std::string::npos) << r.command << ": no '" << name << "' in\n" << r.err;
  }
  topomap::testing::TempDir dir, scratch;
};

/// The data object the page embeds (between its <script id="topomap-data"> tags).
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"topomap-data\">";
  const std::size_t begin = page.find(open);
  if (begin == std::string::npos) return nullptr;
  const std::size_t end = page.find("</script>", begin);
  return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

TEST_F(CliBasics, VersionPrintsTheProjectVersionOfCMakeLists) {
  const std::string cmake = read_all(fs::path(TOPOMAP_SOURCE_DIR) / "CMakeLists.txt");
  std::smatch version;
  ASSERT_TRUE(std::regex_search(cmake, version, std::regex(R"(project\(topomap VERSION ([0-9.]+))")));
  const CliRun r = run({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "topomap " + version[1].str() + "\n");
}

TEST_F(CliBasics, NoArgumentsPrintsTheHelpWithEverySubcommand) {
  const CliRun bare = run({});
  const CliRun help = run({"--help"});
  EXPECT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_TRUE(bare.err.empty()) << bare.err;
  EXPECT_EQ(bare.out, help.out) << "topomap alone should print what topomap --help prints";
  EXPECT_NE(bare.out.find("Usage: topomap"), std::string::npos) << bare.out;
  for (const char* sub : {"build", "simulate", "polytope", "pgo", "query", "export", "view"})
    EXPECT_NE(bare.out.find(std::string("\n  ") + sub + " "), std::string::npos) << sub << " missing in\n"
                                                                                 << bare.out;
}

TEST_F(CliBasics, ViewWritesOneSelfContainedPageWithTheMapsData) {
  const std::string map = make_map();
  const CliRun r = run({"view", map, "--points", "50"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = read_all(file("map.html"));  // the default: MAP with .html
  EXPECT_NE(r.out.find("6 polytopes"), std::string::npos) << r.out;
  // Nothing is fetched: no external script, style sheet or import.
  for (const char* external : {"<script src", "<link", "import(", "importmap"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  const nlohmann::json data = page_data(page);
  ASSERT_TRUE(data.is_object());
  const topomap::mapping::TopoMap loaded = topomap::mapping::load_map(map);
  ASSERT_EQ(data["polytopes"].size(), loaded.polytopes.size());
  ASSERT_EQ(data["keyframes"].size(), loaded.keyframes.size());
  EXPECT_EQ(data["edges"].size(), loaded.edges.size());
  EXPECT_TRUE(data["loops"].is_null()) << "no metrics.json beside the map: loops unknown";
  EXPECT_GT(data["summary"]["points"].get<std::size_t>(), 0u);
  EXPECT_LE(data["summary"]["points"].get<std::size_t>(), 50u);
  // The optimised vertices are the map's, to the data's rounding step.
  for (std::size_t k = 0; k < loaded.polytopes.size(); ++k) {
    const auto& vertices = loaded.polytopes[k].vertices_world;
    const nlohmann::json& v = data["polytopes"][k]["v"];
    ASSERT_EQ(v.size(), 3 * vertices.size()) << "polytope " << k;
    for (std::size_t i = 0; i < vertices.size(); ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[3 * i + c].get<double>(), vertices[i](c), 1e-4);
  }
}

TEST_F(CliBasics, ViewDrawsTheLoopsOfMetricsJsonAndRefusesBadOnes) {
  const std::string map = make_map();
  write("metrics.json", R"({"keyframes": 6, "polytopes": 6, "loop_keyframes": [[0, 5], [1, 4]]})");
  ASSERT_EQ(run({"view", map, "--out", file("a.html")}).exit_code, 0);
  EXPECT_EQ(page_data(read_all(file("a.html")))["loops"], nlohmann::json::parse("[[0, 5], [1, 4]]"));

  write("bad.json", R"({"loop_keyframes": [[0, 5], [1, 40]]})");
  expect_refused(run({"view", map, "--metrics", file("bad.json"), "--out", file("b.html")}),
                 {"bad.json", "40", "6 keyframes"});
  write("pair.json", R"({"loop_keyframes": [[0, 5], [1]]})");
  expect_refused(run({"view", map, "--metrics", file("pair.json"), "--out", file("b.html")}),
                 {"pair.json", "/loop_keyframes/1"});
  write("text.json", "not json");
  expect_refused(run({"view", map, "--metrics", file("text.json"), "--out", file("b.html")}),
                 {"text.json", "is not JSON"});
  write("other.json", R"({"keyframes": 99, "loop_keyframes": []})");
  expect_refused(run({"view", map, "--metrics", file("other.json"), "--out", file("b.html")}),
                 {"other.json", "not the metrics of this map"});
  EXPECT_FALSE(fs::exists(file("b.html"))) << "a refused view wrote its page";
}

TEST_F(CliBasics, ViewRefusesAnOutputThatIsTheMapAndBadOptions) {
  const std::string map = make_map();
  const std::string before = read_all(map);
  expect_refused(run({"view", map, "--out", map}), {"--out", "same file as the map"});
  EXPECT_EQ(read_all(map), before) << "the map changed";
  CliRun r = run({"view", map, "--path", "0", "0", "nan", "1", "1", "0"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--path"), std::string::npos) << r.err;
  r = run({"view", map, "--poses", "truth"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--poses"), std::string::npos) << r.err;
  expect_refused(run({"view", file("missing.topomap")}), {"missing.topomap"});
  EXPECT_FALSE(fs::exists(file("map.html")));
}

}  // namespace
