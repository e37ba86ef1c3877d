// The real and standard benchmark graphs of ../shared/data/posegraphs, solved from the files' own
// vertices; reference chi2 values (g2o convention) from ../shared/data/README.md.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "posegraph/compare.hpp"
#include "posegraph/edge_error.hpp"
#include "posegraph/false_loops.hpp"
#include "posegraph/g2o_reader.hpp"
#include "posegraph/g2o_writer.hpp"
#include "posegraph/solver.hpp"

namespace topomap::posegraph {
namespace {

std::string graph_path(const std::string& name) {
  return std::string(TOPOMAP_SHARED_DIR) + "/data/posegraphs/" + name + ".g2o";
}

struct Reference {
  std::string name;
  std::size_t nodes;
  std::size_t edges;
  double chi2_final;
};

void PrintTo(const Reference& reference, std::ostream* out) {
  *out << reference.name;
}

class RealGraph : public ::testing::TestWithParam<Reference> {};

TEST_P(RealGraph, FinalChi2IsWithinOnePercentOfTheReference) {
  const Reference& ref = GetParam();
  const std::string path = graph_path(ref.name);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  PoseGraph graph = read_g2o(path);
  EXPECT_EQ(graph.nodes().size(), ref.nodes);
  EXPECT_EQ(graph.edges().size(), ref.edges);
  const SolveSummary summary = solve(graph);
  EXPECT_TRUE(summary.usable) << summary.message;
  EXPECT_NEAR(summary.chi2_final, ref.chi2_final, 0.01 * ref.chi2_final);
  EXPECT_NEAR(chi2(graph), summary.chi2_final, 1e-12 * summary.chi2_final);
}

INSTANTIATE_TEST_SUITE_P(Benchmarks, RealGraph,
                         ::testing::Values(Reference{"parking-garage", 1661, 6275, 1.2387},
                                           Reference{"intel", 1728, 2512, 45.00},
                                           Reference{"sphere2500", 2500, 4949, 727.15},
                                           Reference{"city10000", 10000, 20687, 511.98}),
                         [](const ::testing::TestParamInfo<Reference>& test) {
                           std::string name = test.param.name;
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(RealGraphs, ParkingGarageInitialChi2MatchesG2o) {
  // A check of the chi2 convention that does not depend on the solver.
  const std::string path = graph_path("parking-garage");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  EXPECT_NEAR(chi2(read_g2o(path)), 16720.02, 0.01);
}

TEST(RealGraphs, WritingAndReadingBackKeepsChi2) {
  const std::string path = graph_path("intel");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  PoseGraph graph = read_g2o(path);
  solve(graph);
  std::stringstream text;
  write_g2o(text, graph);
  const PoseGraph back = parse_g2o(text, "intel (written)");
  EXPECT_NEAR(chi2(back), chi2(graph), 1e-9 * chi2(graph));
}

TEST(RealGraphs, IntelWithTenPercentFalseLoopsRecoversTheCleanSolution) {
  const std::string path = graph_path("intel");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  PoseGraph clean = read_g2o(path);
  solve(clean);
  G2oReadOptions read_options;
  read_options.loop_loss = RobustLoss::cauchy(1.0);
  PoseGraph corrupted = read_g2o(path, read_options);
  const std::size_t true_edges = corrupted.edges().size();
  FalseLoopOptions false_loops;
  false_loops.fraction = 0.1;
  EXPECT_EQ(add_false_loops(corrupted, false_loops), 251u);
  SolverOptions options;
  options.reject_loop_chi2 = 100.0;
  const SolveSummary summary = solve(corrupted, options);
  ASSERT_TRUE(summary.usable) << summary.message;
  EXPECT_EQ(summary.rejected_edges.size(), 251u);
  for (const std::size_t k : summary.rejected_edges) EXPECT_GE(k, true_edges) << "a true loop was rejected";
  EXPECT_NEAR(summary.chi2_final_kept, chi2(clean), 1e-6 * chi2(clean));
  const PoseDistance distance = pose_distance(clean, corrupted);
  EXPECT_LT(distance.max_translation, 0.01);
  EXPECT_LT(distance.max_rotation, 0.001);
}

// Issue 12: near-identity false loops (perceptual aliasing). The fixed gate keeps some of them (a
// "same place" loop between nodes that are close has a small chi2); the calibrated gate, at 1000 times
// intel's own residual level, rejects exactly the false loops of either kind.
TEST(RealGraphs, IntelNearIdentityFalseLoopsAreCaughtByTheCalibratedGate) {
  const std::string path = graph_path("intel");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  PoseGraph clean = read_g2o(path);
  solve(clean);
  for (const bool calibrated : {false, true}) {
    G2oReadOptions read_options;
    read_options.loop_loss = RobustLoss::cauchy(1.0);
    PoseGraph corrupted = read_g2o(path, read_options);
    const std::size_t true_edges = corrupted.edges().size();
    FalseLoopOptions false_loops;
    false_loops.kind = FalseLoopKind::kNearIdentity;
    false_loops.fraction = 0.1;
    ASSERT_EQ(add_false_loops(corrupted, false_loops), 251u);
    SolverOptions options;
    options.reject_loop_chi2 = 100.0;
    options.reject_loop_calibrated = calibrated ? 1000.0 : 0.0;
    const SolveSummary summary = solve(corrupted, options);
    ASSERT_TRUE(summary.usable && summary.converged) << summary.message;
    std::size_t false_rejected = 0;
    for (const std::size_t k : summary.rejected_edges) false_rejected += k >= true_edges ? 1 : 0;
    const PoseDistance distance = pose_distance(clean, corrupted);
    if (calibrated) {
      EXPECT_EQ(summary.rejected_edges.size(), 251u);
      EXPECT_EQ(false_rejected, 251u) << "a true loop was rejected";
      EXPECT_LT(distance.max_translation, 0.01);
    } else {
      EXPECT_LT(false_rejected, 251u) << "the fixed gate was expected to keep some near-identity loops";
      EXPECT_GT(distance.max_translation, 0.05);
    }
  }
}

TEST(RealGraphs, Torus3DReachesAtLeastThePublishedLocalMinimum) {
  // About half a minute single-threaded: tools/test.sh sets TOPOMAP_SLOW_TESTS=1 for its Release stage;
  // the sanitizer stage, ten times slower, leaves it out.
  if (std::getenv("TOPOMAP_SLOW_TESTS") == nullptr) GTEST_SKIP() << "slow (~30 s): set TOPOMAP_SLOW_TESTS=1";
  const std::string path = graph_path("torus3D");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  PoseGraph graph = read_g2o(path);
  const SolveSummary summary = solve(graph);
  EXPECT_TRUE(summary.usable) << summary.message;
  EXPECT_LT(summary.chi2_final, 27913.0 * 1.01);
}

}  // namespace
}  // namespace topomap::posegraph

namespace topomap::posegraph {
namespace {

// Issue 12, the pairwise-consistency gate: ONE setting (the benchmark's, docs/benchmarks.md, the same for
// sphere2500 and parking-garage) rejects exactly intel's 251 false loops of either kind before solving,
// with the chi2 gate after it, and no true loop; the result is the clean solution.
TEST(RealGraphs, IntelFalseLoopsOfEitherKindAreRejectedByTheConsistencyGate) {
  const std::string path = graph_path("intel");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  PoseGraph clean = read_g2o(path);
  solve(clean);
  for (const FalseLoopKind kind : {FalseLoopKind::kNearIdentity, FalseLoopKind::kRandom}) {
    G2oReadOptions read_options;
    read_options.loop_loss = RobustLoss::cauchy(1.0);
    PoseGraph corrupted = read_g2o(path, read_options);
    const std::size_t true_edges = corrupted.edges().size();
    FalseLoopOptions false_loops;
    false_loops.kind = kind;
    false_loops.fraction = 0.1;
    ASSERT_EQ(add_false_loops(corrupted, false_loops), 251u);
    SolverOptions options;
    options.reject_inconsistent = 300.0;
    options.reject_loop_calibrated = 2000.0;
    const SolveSummary summary = solve(corrupted, options);
    ASSERT_TRUE(summary.usable && summary.converged) << summary.message;
    EXPECT_GE(summary.inconsistent_edges.size(), 240u) << "the consistency gate does most of the work";
    EXPECT_EQ(summary.rejected_edges.size(), 251u);
    for (const std::size_t k : summary.rejected_edges) EXPECT_GE(k, true_edges) << "a true loop was rejected";
    EXPECT_LT(pose_distance(clean, corrupted).max_translation, 0.01);
  }
}

}  // namespace
}  // namespace topomap::posegraph
