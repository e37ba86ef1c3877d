// `topomap pgo` as issue 12 asks: every refused input or option is a clear non-zero exit naming the file
// or option, nothing is written (a previous --out stays byte-identical), nothing blocks or runs long, and a
// solve that stops on its iteration cap is not reported as a usable result.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using topomap::testing::TempDir;

const std::string kProgram = std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap";
/// Every run here is on a graph of at most 40 nodes: more than this is a hang.
constexpr int kTimeoutSeconds = 10;

struct Outcome {
  int status = -1;
  std::string out, err;
  double seconds = 0.0;
};

/// Runs `topomap pgo ARGS` under `timeout`, so that a blocking open shows as status 124, not a stuck test.
Outcome pgo(const TempDir& dir, const std::string& args) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const auto start = std::chrono::steady_clock::now();
  const int raw = std::system(("timeout " + std::to_string(kTimeoutSeconds) + " " + kProgram + " pgo " +
                               args + " > " + out + " 2> " + err + " < /dev/null")
                                  .c_str());
  Outcome run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.status = WEXITSTATUS(raw);
  std::ostringstream o, e;
  o << std::ifstream(out).rdbuf();
  e << std::ifstream(err).rdbuf();
  run.out = o.str();
  run.err = e.str();
  return run;
}

std::string slurp(const std::string& path) {
  std::ostringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  return text.str();
}

/// An SE(2) ring of `count` nodes, 1 m steps, loops from every 5th node to the one 10 on; the vertices
/// are the truth bent by a growing heading error, so that one iteration does not converge.
std::string ring_se2(int count, int first_id = 0) {
  std::ostringstream g;
  g.precision(17);
  const double step = 2.0 * M_PI / count;
  for (int i = 0; i < count; ++i) {
    const double a = step * i, bend = 0.02 * i;
    g << "VERTEX_SE2 " << first_id + i << ' ' << 10 * std::cos(a + bend) << ' ' << 10 * std::sin(a + bend)
      << ' ' << a + M_PI / 2 + 2 * bend << '\n';
  }
  auto edge = [&](int i, int j) {
    const double da = step * (j - i), d = 2 * 10 * std::sin(da / 2);
    g << "EDGE_SE2 " << first_id + i << ' ' << first_id + j << ' ' << d * std::cos(da / 2) << ' '
      << d * std::sin(da / 2) << ' ' << da << " 100 0 0 100 0 400\n";
  };
  for (int i = 0; i + 1 < count; ++i) edge(i, i + 1);
  for (int i = 0; i + 10 < count; i += 5) edge(i, i + 10);
  return g.str();
}

class PgoCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
    graph_ = dir_.write("ring.g2o", ring_se2(40));
    out_ = dir_.write("previous.g2o", "a previous result that must survive a failed run\n");
  }
  /// The run failed with `status`, said `expected` on stderr, quickly, and left --out as it was.
  void expect_refused(const std::string& args, int status, const std::string& expected) {
    const Outcome run = pgo(dir_, args);
    EXPECT_EQ(run.status, status) << args << "\n" << run.err;
    EXPECT_NE(run.err.find(expected), std::string::npos) << args << "\nstderr: " << run.err;
    EXPECT_LT(run.seconds, kTimeoutSeconds) << args;
    EXPECT_EQ(slurp(out_), "a previous result that must survive a failed run\n") << args;
  }
  TempDir dir_;
  std::string graph_, out_;
};

TEST_F(PgoCommand, ConvergedSolveIsUsableAndWritten) {
  const Outcome run = pgo(dir_, graph_ + " --out " + out_ + " --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  EXPECT_TRUE(r["converged"].get<bool>());
  EXPECT_TRUE(r["usable"].get<bool>());
  EXPECT_TRUE(r["written"].get<bool>());
  EXPECT_EQ(r["components"].get<int>(), 1);
  EXPECT_LT(r["chi2_final"].get<double>(), 1e-6);
  EXPECT_EQ(slurp(out_).rfind("VERTEX_SE2 0 ", 0), 0u);
}

TEST_F(PgoCommand, LoopChi2ReportsTheKeptLoopsTrueAndFalseApart) {
  // Without a gate every loop is kept and the false ones added are among them.
  Outcome run = pgo(dir_, graph_ + " --false-loops 0.2 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  nlohmann::json r = nlohmann::json::parse(run.out);
  ASSERT_GT(r["false_loops_added"].get<int>(), 0);
  EXPECT_EQ(r["loop_chi2"]["kept"].get<int>(), r["loop_edges"].get<int>());
  ASSERT_TRUE(r["loop_chi2"]["max_false"].is_number());
  EXPECT_GE(r["loop_chi2"]["max_false"].get<double>(), r["loop_chi2"]["median"].get<double>());
  // With the gate at chi2 1 the false loops go, and every loop kept passes the gate at the result.
  run = pgo(dir_, graph_ + " --false-loops 0.2 --reject-chi2 1 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["rejected_false_loops"].get<int>(), r["false_loops_added"].get<int>());
  EXPECT_EQ(r["loop_chi2"]["kept"].get<int>(), r["loop_edges"].get<int>() - r["rejected_loops"].get<int>());
  EXPECT_TRUE(r["loop_chi2"]["max_false"].is_null());
  EXPECT_LE(r["loop_chi2"]["max_true"].get<double>(), 1.0);
  EXPECT_LE(r["loop_chi2"]["median"].get<double>(), r["loop_chi2"]["max_true"].get<double>());
}

TEST_F(PgoCommand, IterationCapIsNotConvergedExitFourAndWritesNothing) {
  const Outcome run = pgo(dir_, graph_ + " --iterations 1 --out " + out_ + " --json");
  EXPECT_EQ(run.status, 4) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  EXPECT_FALSE(r["converged"].get<bool>());
  EXPECT_FALSE(r["usable"].get<bool>());
  EXPECT_FALSE(r["written"].get<bool>());
  EXPECT_NE(run.err.find("not written"), std::string::npos) << run.err;
  EXPECT_EQ(slurp(out_), "a previous result that must survive a failed run\n");
  // Asked for, the unconverged result is written, and the status still says so.
  const Outcome kept = pgo(dir_, graph_ + " --iterations 1 --keep-unconverged --out " + out_);
  EXPECT_EQ(kept.status, 4) << kept.err;
  EXPECT_EQ(slurp(out_).rfind("VERTEX_SE2 0 ", 0), 0u);
}

TEST_F(PgoCommand, NonFiniteAndOutOfRangeOptionsAreRefusedByName) {
  const std::vector<std::string> options = {
      "--iterations",        "--threads",    "--time-limit",          "--function-tolerance",
      "--initial-radius",    "--loss-scale", "--reject-chi2",         "--reject-calibrated",
      "--false-loops",       "--seed",       "--reject-inconsistent", "--consistency-window",
      "--chain-disagreement"};
  for (const std::string& option : options) {
    for (const char* value : {"nan", "inf", "-inf", "1e300", "-5"}) {
      expect_refused(graph_ + " " + option + " " + value + " --out " + out_, 105, option);
    }
  }
  // Ceres would refuse this radius only in its log (it must not exceed its maximum, 1e16).
  expect_refused(graph_ + " --initial-radius 1e20 --out " + out_, 105, "--initial-radius: '1e20' is outside");
  expect_refused(graph_ + " --consistency-window 0 --out " + out_, 105, "--consistency-window");
  expect_refused(graph_ + " --loss tukey --out " + out_, 105, "--loss");
  expect_refused(graph_ + " --false-loop-kind sometimes --out " + out_, 105, "--false-loop-kind");
}

TEST_F(PgoCommand, OutputEqualToAnInputIsRefusedBeforeAnythingIsWritten) {
  const std::string before = slurp(graph_);
  const Outcome same = pgo(dir_, graph_ + " --out " + graph_);
  EXPECT_EQ(same.status, 1);
  EXPECT_NE(same.err.find("same file as the input graph"), std::string::npos) << same.err;
  EXPECT_EQ(slurp(graph_), before);
  // Through another spelling of the same path, and as the --compare graph.
  const std::string other_spelling = dir_.path().string() + "/./ring.g2o";
  EXPECT_EQ(pgo(dir_, graph_ + " --out " + other_spelling).status, 1);
  EXPECT_EQ(slurp(graph_), before);
  const std::string reference = dir_.write("reference.g2o", ring_se2(40));
  expect_refused(graph_ + " --compare " + reference + " --out " + reference, 1, "--compare");
  EXPECT_EQ(slurp(reference), ring_se2(40));
}

TEST_F(PgoCommand, FifoGraphIsRefusedWithoutBlocking) {
  const std::string fifo = dir_.file("graph.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(fifo + " --out " + out_, 1, "FIFO");
  expect_refused(graph_ + " --compare " + fifo + " --out " + out_, 1, "FIFO");
}

TEST_F(PgoCommand, AbsurdOrNonFiniteNumbersInTheFileAreErrorsNamingTheLine) {
  const std::string base = ring_se2(40);
  const std::vector<std::pair<std::string, std::string>> corrupt = {
      {"VERTEX_SE2 0 1e30 0 0\n", "position"},
      {"VERTEX_SE2 0 0 0 1e30\n", "angle"},
      {"VERTEX_SE2 0 nan 0 0\n", "not a finite number"},
      {"VERTEX_SE2 0 0 inf 0\n", "not a finite number"},
  };
  for (const auto& [line, what] : corrupt) {
    // The first line replaced: the error names line 1 of the file.
    const std::string text = line + base.substr(base.find('\n') + 1);
    const std::string path = dir_.write("corrupt.g2o", text);
    expect_refused(path + " --out " + out_, 1, path + ":1: field");
    expect_refused(path + " --out " + out_, 1, what);
  }
  const std::string edge = dir_.write("edge.g2o", base + "EDGE_SE2 0 20 1 1 0 1e30 0 0 100 0 400\n");
  expect_refused(edge + " --out " + out_, 1,
                 edge + ":" + std::to_string(1 + std::count(base.begin(), base.end(), '\n')) + ": field 7");
}

TEST_F(PgoCommand, EmptyGraphIsAnErrorNamingTheFile) {
  const std::string empty = dir_.write("empty.g2o", "# nothing but a comment\n\n");
  expect_refused(empty + " --out " + out_, 1, empty + ": no vertex or edge lines");
}

TEST_F(PgoCommand, SeveralComponentsWarnAndEachKeepsItsOwnGauge) {
  // Two rings with no edge between them; the second's first vertex is where the file puts it.
  const std::string path = dir_.write("two.g2o", ring_se2(40, 0) + ring_se2(40, 100));
  const Outcome run = pgo(dir_, path + " --json --out " + out_);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("warning: " + path + " has 2 connected components (nodes: 40, 40)"),
            std::string::npos)
      << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["components"].get<int>(), 2);
  EXPECT_TRUE(r["converged"].get<bool>());
  EXPECT_LT(r["chi2_final"].get<double>(), 1e-6);
  const std::string written = slurp(out_);
  EXPECT_NE(written.find("FIX 0\n"), std::string::npos);
  EXPECT_NE(written.find("FIX 100\n"), std::string::npos);
}

TEST_F(PgoCommand, CompareRefusesAnotherDimensionOrOtherNodes) {
  const std::string se3 =
      dir_.write("se3.g2o",
                 "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n"
                 "EDGE_SE3:QUAT 0 1 1 0 0 0 0 0 1 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n");
  expect_refused(graph_ + " --compare " + se3 + " --out " + out_, 1, "SE(2) graph and " + se3 + " an SE(3)");
  const std::string fewer = dir_.write("fewer.g2o", ring_se2(39));
  expect_refused(graph_ + " --compare " + fewer + " --out " + out_, 1,
                 "node 39 of " + graph_ + " is not in " + fewer);
  const std::string shifted = dir_.write("shifted.g2o", ring_se2(40, 1));
  expect_refused(graph_ + " --compare " + shifted + " --out " + out_, 1, "node 0 of " + graph_);
}

}  // namespace
