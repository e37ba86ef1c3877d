// `topomap export`, `query` and `simulate` given bad input, as a user runs them: every refusal exits
// non-zero naming the file or option, without a signal, within 10 s on a small map, and leaves no output
// or the previous one byte-identical. One hand-made file or argument per cause.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "mapping/mapfile/map_file.hpp"
#include "tests/support/synthetic_map.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tools/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using topomap::testing::CliRun;
using topomap::testing::names_in;
using topomap::testing::read_all;

constexpr double kMaxSeconds = 10.0;  ///< a refusal on a small input takes less than this, seconds

/// A refusal: non-zero exit (1, or CLI11's code for a bad option), no signal, no hang, and stderr holding
/// every one of `named`.
void expect_refused(const CliRun& r, std::initializer_list<std::string> named) {
  EXPECT_EQ(r.signal, 0) << r.command << " was ended by signal " << r.signal;
  EXPECT_FALSE(r.timed_out) << r.command;
  EXPECT_LT(r.seconds, kMaxSeconds) << r.command;
  EXPECT_NE(r.exit_code, 0) << r.command << "\n" << r.out;
  for (const std::string& name : named)
    EXPECT_NE(r.err.find(name), std::string::npos) << r.command << ": no '" << name << "' in\n" << r.err;
}

class CliTrust : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap"))
      GTEST_SKIP() << "no build/bin/topomap (build the topomap target)";
    topomap::mapping::SyntheticMapOptions options;
    options.columns = 5;
    options.rows = 2;
    options.ray_planes = 8;
    options.drift_yaw_rad = 0.02;  // odometry differs: the SVG has two panels
    fs::create_directories(dir.path() / "work");
    map = file("map.topomap");
    topomap::mapping::save_map(map, topomap::mapping::make_synthetic_map(options));
  }
  CliRun run(const std::vector<std::string>& args, rlim_t file_limit_bytes = 0,
             const char* path_variable = nullptr) const {
    return topomap::testing::run_topomap(args, scratch.path(), file_limit_bytes, path_variable);
  }
  std::string file(const std::string& name) const { return (dir.path() / "work" / name).string(); }
  /// `query MAP arguments...` is refused, its message names every string of `named`, nothing is printed.
  void expect_query_refused(const std::string& map_path, const std::vector<std::string>& arguments,
                            const std::vector<std::string>& named) const {
    std::vector<std::string> args = {"query", map_path};
    args.insert(args.end(), arguments.begin(), arguments.end());
    const CliRun r = run(args);
    expect_refused(r, {});
    for (const std::string& name : named)
      EXPECT_NE(r.err.find(name), std::string::npos) << r.command << "\n" << r.err;
    EXPECT_EQ(r.out, "") << r.command << ": no answer is printed";
  }
  std::set<std::string> names() const { return names_in(dir.path() / "work"); }

  topomap::testing::TempDir dir, scratch;  // outputs in dir/work; the program's stdout and stderr in scratch
  std::string map;
};

TEST_F(CliTrust, ExportWritesEachViewWholeAndPngAloneLeavesNoSvg) {
  const CliRun all =
      run({"export", map, "--ply", file("m.ply"), "--svg", file("m.svg"), "--png", file("m.png")});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_EQ(read_all(file("m.ply")).rfind("ply\n", 0), 0u);
  EXPECT_NE(read_all(file("m.svg")).find("</svg>"), std::string::npos);
  EXPECT_EQ(read_all(file("m.png")).substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(names(), (std::set<std::string>{"map.topomap", "m.ply", "m.svg", "m.png"}));

  const CliRun png = run({"export", map, "--png", file("alone.png")});
  ASSERT_EQ(png.exit_code, 0) << png.err;
  EXPECT_EQ(read_all(file("alone.png")), read_all(file("m.png"))) << "the same top view";
  EXPECT_EQ(names(), (std::set<std::string>{"map.topomap", "m.ply", "m.svg", "m.png", "alone.png"}))
      << "no stray .svg or temporary file";
}

TEST_F(CliTrust, ExportFailedWriteLeavesThePreviousFileByteIdentical) {
  const std::string previous = "the previous, good file\n";
  for (const char* option : {"--ply", "--svg", "--png", "--json"}) {
    const std::string out = file(std::string("view") + (option + 1));
    std::ofstream(out, std::ios::binary) << previous;
    const std::set<std::string> before = names();
    const CliRun r = run({"export", map, option, out}, 1024);  // every view is larger than 1 KB
    expect_refused(r, {out, "cannot write"});
    EXPECT_EQ(read_all(out), previous) << option;
    EXPECT_EQ(names(), before) << option << ": the temporary file is removed";
  }
}

TEST_F(CliTrust, ExportWithAFailedOrMissingRendererWritesNoView) {
  const std::string previous = "the previous, good file\n";
  std::ofstream(file("top.png"), std::ios::binary) << previous;
  std::ofstream(file("top.svg"), std::ios::binary) << previous;
  const fs::path fake = scratch.path() / "fake";  // a renderer that fails, one that writes no PNG, none
  fs::create_directories(fake);
  const std::vector<std::pair<std::string, std::string>> renderers = {
      {"#!/bin/sh\necho 'cannot parse the SVG' >&2\nexit 3\n", "cannot parse the SVG"},
      {"#!/bin/sh\necho 'not a png'\n", "not a PNG"},
      {"#!/bin/sh\nkill -SEGV $$\n", "signal 11"},
      {"", "could not be started"}};
  for (const auto& [script, said] : renderers) {
    const std::string renderer = (fake / "rsvg-convert").string();
    fs::remove(renderer);
    if (!script.empty()) {
      std::ofstream(renderer) << script;
      fs::permissions(renderer, fs::perms::owner_all);
    }
    const CliRun r =
        run({"export", map, "--svg", file("top.svg"), "--png", file("top.png"), "--ply", file("top.ply")}, 0,
            fake.c_str());
    expect_refused(r, {"--png", file("top.png"), said});
    EXPECT_EQ(read_all(file("top.png")), previous);
    EXPECT_EQ(read_all(file("top.svg")), previous) << "no view is written when one cannot be made";
    EXPECT_EQ(names(), (std::set<std::string>{"map.topomap", "top.png", "top.svg"}));
  }
}

TEST_F(CliTrust, ExportOutputEqualToAnInputOrAnotherOutputIsRefusedBeforeWriting) {
  const std::string map_bytes = read_all(map);
  expect_refused(run({"export", map, "--svg", map}), {"--svg", "map"});
  const std::string same_by_another_spelling = (dir.path() / "work" / "." / "map.topomap").string();
  expect_refused(run({"export", map, "--ply", same_by_another_spelling}), {"--ply", "map"});
  fs::create_symlink(map, file("link.ply"));
  expect_refused(run({"export", map, "--ply", file("link.ply")}), {"--ply", "map"});
  EXPECT_EQ(read_all(map), map_bytes);

  expect_refused(run({"export", map, "--svg", file("x"), "--png", file("x")}), {"--svg and --png"});
  expect_refused(run({"export", map, "--ply", file("y"), "--svg", file("./y")}), {"--ply and --svg"});
  expect_refused(run({"export", map, "--json", map}), {"--json", "map"});
  expect_refused(run({"export", map, "--ply", file("z"), "--json", file("z")}), {"--ply and --json"});
  EXPECT_EQ(names(), (std::set<std::string>{"map.topomap", "link.ply"})) << "nothing was written";
}

TEST_F(CliTrust, ExportIntoAFolderOrFifoOrWithBadOptionsIsRefused) {
  fs::create_directories(file("folder.svg"));
  expect_refused(run({"export", map, "--svg", file("folder.svg")}), {"folder.svg", "is a directory"});
  ASSERT_EQ(mkfifo(file("pipe.ply").c_str(), 0600), 0);
  expect_refused(run({"export", map, "--ply", file("pipe.ply")}), {"pipe.ply", "FIFO"});
  expect_refused(run({"export", map, "--svg", file("no/such/folder.svg")}), {"no/such/folder.svg"});
  expect_refused(run({"export", map}), {"--ply", "--svg", "--png"});
  expect_refused(run({"export", map, "--ply", file("p.ply"), "--poses", "truth"}), {"--poses", "truth"});
  EXPECT_EQ(names(), (std::set<std::string>{"map.topomap", "folder.svg", "pipe.ply"}));
}

TEST_F(CliTrust, AMapThatIsAFifoFolderMissingOrTruncatedIsRefusedQuickly) {
  ASSERT_EQ(mkfifo(file("fifo.topomap").c_str(), 0600), 0);  // no writer: opening it would block forever
  fs::create_directories(file("folder.topomap"));
  const std::string bytes = read_all(map);
  std::ofstream(file("cut.topomap"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::vector<std::pair<std::string, std::string>> cases = {{"fifo.topomap", "FIFO"},
                                                                  {"folder.topomap", "is a directory"},
                                                                  {"missing.topomap", "no such file"},
                                                                  {"cut.topomap", "byte"}};
  for (const auto& [name, what] : cases) {
    expect_refused(run({"query", file(name), "info"}), {file(name), what});
    expect_refused(run({"query", file(name), "contains", "0", "0", "0"}), {file(name), what});
    expect_refused(run({"export", file(name), "--svg", file("out.svg")}), {file(name), what});
  }
  EXPECT_FALSE(fs::exists(file("out.svg")));
}

TEST_F(CliTrust, QueryRefusesNonFiniteOrMalformedArgumentsNamingThem) {
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"contains", "nan", "0", "0"}, {"X", "'nan'", "finite"}},
      {{"contains", "0", "inf", "0"}, {"Y", "'inf'", "finite"}},
      {{"contains", "0", "0", "-inf"}, {"'-inf'", "finite"}},  // CLI11 sees the option -i here
      {{"contains", "0", "-nan", "0"}, {"'-nan'", "finite"}},
      {{"contains", "0", "0", "0", "--jsn"}, {"'--jsn'", "unknown option"}},
      {{"contains", "0", "0", "1e400"}, {"Z", "'1e400'", "finite"}},
      {{"contains", "1,5", "0", "0"}, {"X", "'1,5'", "not a number"}},
      {{"contains", "", "0", "0"}, {"X", "not a number"}},
      {{"path", "0", "0", "0", "1", "NaN", "0"}, {"Y2", "'NaN'"}},
      {{"path", "0", "0", "0", "1", "2"}, {"'path' takes 6 arguments", "5 were given"}},
      {{"contains", "1", "2"}, {"'contains' takes 3 arguments", "2 were given"}},
      {{"connected", "1.5", "0"}, {"I", "'1.5'", "whole number"}},
      {{"connected", "0", "1e3"}, {"J", "'1e3'", "whole number"}},
      {{"inside", "0", "0", "0"}, {"unknown question 'inside'"}},
  };
  for (const auto& [arguments, named] : cases) expect_query_refused(map, arguments, named);
  // The same questions with good arguments are answered (exit 0), also for far and tiny coordinates.
  for (const std::vector<std::string>& good : {std::vector<std::string>{"contains", "0", "0", "0"},
                                               {"contains", "1e300", "-1e300", "1e-400"},
                                               {"path", "0", "0", "0", "-1.5", "0.5", "0"},
                                               {"connected", "0", "-7"}}) {
    std::vector<std::string> args = {"query", map};
    args.insert(args.end(), good.begin(), good.end());
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
  }
}

/// The largest |difference| between a JSON [x, y, z] and p.
double distance(const nlohmann::json& j, const Eigen::Vector3d& p) {
  return (Eigen::Vector3d(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()) - p)
      .cwiseAbs()
      .maxCoeff();
}

TEST_F(CliTrust, ExportJsonReadBackMatchesTheBinaryMapAndQueryPolytopeAnswersTheSame) {
  constexpr double kTolerance = 1e-9;  // metres
  const CliRun r = run({"export", map, "--json", file("map.json")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const topomap::mapping::TopoMap binary = topomap::mapping::load_map(map);
  const nlohmann::json doc = nlohmann::json::parse(read_all(file("map.json")));
  EXPECT_EQ(doc.at("schema_version"), 1);
  ASSERT_EQ(doc.at("polytopes").size(), binary.polytopes.size());
  for (const auto& p : binary.polytopes) {
    const nlohmann::json& j = doc["polytopes"][p.id];
    const nlohmann::json& h = j.at("halfspaces");
    ASSERT_EQ(h.at("offsets").size(), static_cast<std::size_t>(p.b_world.size())) << p.id;
    for (std::size_t k = 0; k < h["offsets"].size(); ++k) {
      EXPECT_LE(distance(h["normals"][k], p.A_world.row(static_cast<Eigen::Index>(k)).transpose()),
                kTolerance);
      EXPECT_NEAR(h["offsets"][k].get<double>(), p.b_world(static_cast<Eigen::Index>(k)), kTolerance);
    }
    ASSERT_EQ(j.at("vertices").size(), p.vertices_world.size()) << p.id;
    for (std::size_t v = 0; v < p.vertices_world.size(); ++v)
      EXPECT_LE(distance(j["vertices"][v], p.vertices_world[v]), kTolerance) << p.id << " vertex " << v;
  }
  ASSERT_EQ(doc.at("edges").size(), binary.edges.size());
  for (const auto& e : doc["edges"]) {
    const Eigen::Vector3d x(e["point"][0].get<double>(), e["point"][1].get<double>(),
                            e["point"][2].get<double>());
    EXPECT_TRUE(binary.polytopes[e["i"].get<std::size_t>()].contains(x) &&
                binary.polytopes[e["j"].get<std::size_t>()].contains(x))
        << e.dump();
  }
  // `query polytope` gives the same object as the export.
  const CliRun q = run({"query", map, "polytope", "3", "--json"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(nlohmann::json::parse(q.out).at("polytope"), doc["polytopes"][3]);
  const CliRun odometry = run({"query", map, "polytope", "3", "--json", "--poses", "odometry"});
  ASSERT_EQ(odometry.exit_code, 0) << odometry.err;
  EXPECT_EQ(nlohmann::json::parse(odometry.out).at("poses"), "odometry");
  EXPECT_NE(nlohmann::json::parse(odometry.out).at("polytope"), doc["polytopes"][3]) << "the odometry drifts";
  const CliRun text = run({"query", map, "polytope", "0"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("polytope 0"), std::string::npos) << text.out;
}

TEST_F(CliTrust, QueryPolytopeRefusesABadIdNamingIt) {
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"polytope", "10"}, {"ID is 10", "10 polytopes", "ids 0..9"}},  // the map has 5 x 2
      {{"polytope", "-1"}, {"ID", "'-1'", "whole number from 0"}},
      {{"polytope", "1.5"}, {"ID", "'1.5'", "whole number"}},
      {{"polytope", "three"}, {"ID", "'three'", "whole number"}},
      {{"polytope", "99999999999999999999"}, {"ID", "whole number"}},
      {{"polytope"}, {"'polytope' takes 1 arguments", "0 were given"}},
      {{"polytope", "1", "--poses", "truth"}, {"--poses", "truth"}},
      {{"path", "0", "0", "0", "1", "0", "0", "--poses", "odometry"}, {"--poses odometry", "'path'"}},
  };
  for (const auto& [arguments, named] : cases) expect_query_refused(map, arguments, named);
}

TEST_F(CliTrust, SimulateRefusesOutOfRangeOptionsWithThePlainRange) {
  const std::string out = file("sequence");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--frames", "nan"}, "[1, 100000] frames"},
      {{"--frames", "0"}, "[1, 100000] frames"},
      {{"--frames", "1e400"}, "[1, 100000] frames"},
      {{"--frames", "100001"}, "[1, 100000] frames"},
      {{"--frames", "1.5"}, "whole number"},
      {{"--first", "18446744073709551615"}, "[0, 100000]"},
      {{"--first", "-1"}, "[0, 100000] frames"},
      {{"--threads", "inf"}, "[0, 256] threads"},
      {{"--threads", "100000"}, "[0, 256] threads"},
      {{"--seed", "-1"}, "[0, 1e+15]"},
      {{"--seed", "nan"}, "[0, 1e+15]"},
      {{"--surface-spacing", "nan"}, "[0.05, 10] m"},
      {{"--surface-spacing", "0"}, "[0.05, 10] m"},
      {{"--surface-spacing", "1e308"}, "[0.05, 10] m"},
      {{"--surface-spacing", "-inf"}, "[0.05, 10] m"},
      {{"--lidar", "hdl32"}, "--lidar"},
  };
  const std::regex long_number("[0-9]{21,}");
  for (const auto& [option, range] : cases) {
    std::vector<std::string> args = {"simulate", "--out", out, "--trajectory", "builtin"};
    args.insert(args.end(), option.begin(), option.end());
    const CliRun r = run(args);
    expect_refused(r, {option[0], range});
    EXPECT_FALSE(std::regex_search(r.err, long_number)) << "no 309-digit bound: " << r.err;
    EXPECT_LT(r.err.size(), 300u) << r.err;
    EXPECT_FALSE(fs::exists(out)) << r.command << ": nothing is written";
  }
}

TEST_F(CliTrust, SimulateRefusesATrajectoryItWouldOverwriteOrCannotRead) {
  const std::string out = file("sequence");
  fs::create_directories(out);
  const std::string poses = out + "/poses.txt", text = "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n";
  std::ofstream(poses) << text;
  for (const std::string& input : {poses, out + "/./poses.txt", out + "/../sequence/poses.txt"}) {
    const CliRun r = run({"simulate", "--out", out, "--frames", "2", "--trajectory", input});
    expect_refused(r, {"--trajectory", "poses.txt", "--out"});
  }
  std::ofstream(out + "/world.json") << text;
  expect_refused(run({"simulate", "--out", out, "--frames", "2", "--trajectory", out + "/world.json"}),
                 {"--trajectory", "world.json"});
  EXPECT_EQ(read_all(poses), text);
  EXPECT_EQ(names_in(out), (std::set<std::string>{"poses.txt", "world.json"})) << "nothing was written";

  ASSERT_EQ(mkfifo(file("fifo.txt").c_str(), 0600), 0);
  expect_refused(run({"simulate", "--out", out, "--trajectory", file("fifo.txt")}), {"fifo.txt", "FIFO"});
  expect_refused(run({"simulate", "--out", out, "--trajectory", file("")}), {"is a directory"});
  expect_refused(run({"simulate", "--out", out, "--trajectory", file("none.txt")}),
                 {"none.txt", "no such file"});
  const std::string not_a_folder = file("file");
  std::ofstream(not_a_folder) << text;
  expect_refused(run({"simulate", "--out", not_a_folder, "--trajectory", "builtin"}),
                 {not_a_folder, "--out"});
  EXPECT_EQ(read_all(not_a_folder), text);
  EXPECT_EQ(names_in(out), (std::set<std::string>{"poses.txt", "world.json"}));
}

}  // namespace
