#include "posegraph/g2o_reader.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "posegraph/g2o_error.hpp"
#include "posegraph/information.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph {
namespace {

const std::string kIdentity21 = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1";

PoseGraph parse(const std::string& text, const G2oReadOptions& options = {}) {
  std::istringstream in(text);
  return parse_g2o(in, "test.g2o", options);
}

/// The message of the G2oError thrown by parsing `text`, checking that it names the line.
std::string error_of(const std::string& text, std::size_t line) {
  try {
    parse(text);
  } catch (const G2oError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.file(), "test.g2o");
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

TEST(G2oReader, ReadsSe3VerticesEdgesAndFix) {
  const PoseGraph graph = parse(
      "# comment\n"
      "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n"
      "\n"
      "VERTEX_SE3:QUAT 1 1 2 3 0 0 0.7071067811865476 0.7071067811865476\n"
      "VERTEX_SE3:QUAT 2 2 2 3 0 0 0 1\n"
      "EDGE_SE3:QUAT 0 1 1 2 3 0 0 0 1 1 0.5 0 0 0 0 2 0 0 0 0 3 0 0 0 4 0 0 5 0 6\n"
      "EDGE_SE3:QUAT 0 2 2 2 3 0 0 0 1" +
      kIdentity21 +
      "\n"
      "FIX 1\n");
  EXPECT_EQ(graph.dimension(), Dimension::kSE3);
  ASSERT_EQ(graph.nodes().size(), 3u);
  EXPECT_TRUE(graph.pose(1).translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_NEAR(yaw_of(graph.pose(1)), M_PI / 2, 1e-12);
  ASSERT_EQ(graph.edges().size(), 2u);
  const Edge& first = graph.edges()[0];
  EXPECT_EQ(first.kind, EdgeKind::kOdometry);
  EXPECT_EQ(first.information(0, 1), 0.5);
  EXPECT_EQ(first.information(1, 0), 0.5);
  EXPECT_EQ(first.information(5, 5), 6.0);
  EXPECT_EQ(first.information(3, 3), 4.0);
  EXPECT_EQ(graph.edges()[1].kind, EdgeKind::kLoop);
  EXPECT_TRUE(graph.is_held(1));
  EXPECT_FALSE(graph.is_held(0));
}

TEST(G2oReader, ReadsSe2AndGivesLoopsTheLoss) {
  G2oReadOptions options;
  options.loop_loss = RobustLoss::cauchy(2.0);
  const PoseGraph graph = parse(
      "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0.5\nVERTEX_SE2 2 1 1 1.0\n"
      "EDGE_SE2 0 1 1 0 0.5 10 1 2 20 3 30\nEDGE_SE2 1 2 0 1 0.5 1 0 0 1 0 1\nEDGE_SE2 2 0 0 0 0 1 0 0 1 0 "
      "1\n",
      options);
  EXPECT_EQ(graph.dimension(), Dimension::kSE2);
  EXPECT_NEAR(yaw_of(graph.pose(1)), 0.5, 1e-15);
  Eigen::Matrix3d expected;
  expected << 10, 1, 2, 1, 20, 3, 2, 3, 30;
  EXPECT_EQ(se2_information(graph.edges()[0].information), expected);
  EXPECT_EQ(graph.edges()[0].loss.type, RobustLoss::Type::kNone);
  EXPECT_EQ(graph.edges()[2].kind, EdgeKind::kLoop);
  EXPECT_EQ(graph.edges()[2].loss.type, RobustLoss::Type::kCauchy);
}

TEST(G2oReader, WithoutVerticesChainsTheEdges) {
  const PoseGraph graph = parse(
      "EDGE_SE2 0 1 1 0 1.5707963267948966 1 0 0 1 0 1\n"
      "EDGE_SE2 1 2 1 0 0 1 0 0 1 0 1\n");
  ASSERT_EQ(graph.nodes().size(), 3u);
  EXPECT_TRUE(graph.pose(2).translation().isApprox(Eigen::Vector3d(1, 1, 0), 1e-12));
  EXPECT_TRUE(graph.is_held(0));
}

TEST(G2oReader, BadLinesNameTheLine) {
  const std::string v0 = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n";
  const std::string v1 = "VERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n";
  EXPECT_NE(error_of(v0 + "VERTEX_XY 1 2 3\n", 2).find("unsupported line type 'VERTEX_XY'"),
            std::string::npos);
  EXPECT_NE(error_of(v0 + "VERTEX_SE3:QUAT 1 1 2 3 0 0 0\n", 2).find("needs 8 values, found 7"),
            std::string::npos);
  EXPECT_NE(error_of(v0 + "VERTEX_SE3:QUAT 1 1 2 x 0 0 0 1\n", 2).find("'x' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("\n\n" + v0 + "VERTEX_SE3:QUAT 1 nan 0 0 0 0 0 1\n", 4).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(v0 + "VERTEX_SE3:QUAT 1.5 0 0 0 0 0 0 1\n", 2).find("not a vertex id"),
            std::string::npos);
  EXPECT_NE(error_of(v0 + "VERTEX_SE3:QUAT 1 0 0 0 0 0 0 0\n", 2).find("quaternion"), std::string::npos);
  EXPECT_NE(error_of(v0 + v0, 2).find("defined twice"), std::string::npos);
  EXPECT_NE(
      error_of(v0 + v1 + "EDGE_SE3:QUAT 0 2 1 0 0 0 0 0 1" + kIdentity21 + "\n", 3).find("not in the graph"),
      std::string::npos);
  EXPECT_NE(
      error_of(v0 + v1 + "EDGE_SE3:QUAT 0 1 1 0 0 0 0 0 1" + " -1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
               3)
          .find("positive semi-definite"),
      std::string::npos);
  EXPECT_NE(error_of(v0 + "VERTEX_SE2 1 0 0 0\n", 2).find("mixed"), std::string::npos);
  EXPECT_NE(error_of(v0 + "FIX 3\n", 2).find("does not exist"), std::string::npos);
  EXPECT_NE(error_of(v0 + "FIX\n", 2).find("at least one"), std::string::npos);
}

TEST(G2oReader, EveryTruncationOrCorruptedFieldIsAG2oErrorNotACrash) {
  const std::string v0 = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n";
  const std::vector<std::string> lines = {"VERTEX_SE3:QUAT 1 1 2 3 0 0 0 1",
                                          "EDGE_SE3:QUAT 0 1 1 2 3 0 0 0 1" + kIdentity21};
  for (const std::string& line : lines) {
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    const std::string vertex1 = line.rfind("EDGE", 0) == 0 ? "VERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n" : "";
    for (std::size_t keep = 1; keep < tokens.size(); ++keep) {
      std::string truncated;
      for (std::size_t k = 0; k < keep; ++k) truncated += tokens[k] + " ";
      EXPECT_THROW(parse(v0 + vertex1 + truncated + "\n"), G2oError) << truncated;
    }
    for (std::size_t bad = 1; bad < tokens.size(); ++bad) {
      for (const char* junk : {"x", "1e999", "inf", "--1", ""}) {
        std::string corrupted;
        for (std::size_t k = 0; k < tokens.size(); ++k)
          corrupted += (k == bad ? junk : tokens[k]) + std::string(" ");
        EXPECT_THROW(parse(v0 + vertex1 + corrupted + "\n"), G2oError) << corrupted;
      }
    }
  }
}

TEST(G2oReader, DisconnectedEdgeOnlyFileAndMissingFileAreErrors) {
  EXPECT_THROW(parse("EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nEDGE_SE2 2 3 1 0 0 1 0 0 1 0 1\n"), G2oError);
  try {
    read_g2o("/nonexistent/graph.g2o");
    ADD_FAILURE() << "no error";
  } catch (const G2oError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/graph.g2o"), std::string::npos);
  }
}

// Found by fuzzing (docs/reliability.md, "Fuzzing"): telling odometry from loops computed from + 1, which
// overflowed for the largest id (undefined; in practice it wrapped and made the edge below odometry).
TEST(G2oReader, LargestIdsDoNotOverflowTheOdometryTest) {
  const PoseGraph graph = parse(
      "VERTEX_SE2 9223372036854775806 0 0 0\n"
      "VERTEX_SE2 9223372036854775807 1 0 0\n"
      "VERTEX_SE2 -9223372036854775808 2 0 0\n"
      "EDGE_SE2 9223372036854775806 9223372036854775807 1 0 0 1 0 0 1 0 1\n"
      "EDGE_SE2 9223372036854775807 -9223372036854775808 1 0 0 1 0 0 1 0 1\n");
  ASSERT_EQ(graph.edges().size(), 2u);
  EXPECT_EQ(graph.edges()[0].kind, EdgeKind::kOdometry);
  EXPECT_EQ(graph.edges()[1].kind, EdgeKind::kLoop);
}

}  // namespace
}  // namespace topomap::posegraph

namespace topomap::posegraph {
namespace {

// Issue 12: numbers no real graph has are a corrupt file, not a pose: each names its line and field.
TEST(G2oReader, AbsurdMagnitudesAreErrorsNamingLineAndField) {
  const std::string vertex = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n";
  EXPECT_NE(
      error_of(vertex + "VERTEX_SE3:QUAT 1 1e30 0 0 0 0 0 1\n", 2).find("field 3 '1e30': position (m) out"),
      std::string::npos);
  EXPECT_NE(error_of("VERTEX_SE2 0 0 0 1e30\n", 1).find("field 5 '1e30': angle (rad) out"),
            std::string::npos);
  EXPECT_NE(error_of("VERTEX_SE2 0 0 -2e9 0\n", 1).find("field 4"), std::string::npos);
  EXPECT_NE(error_of(vertex + "VERTEX_SE3:QUAT 1 0 0 0 0 0 1e30 1e30\n", 2).find("quaternion component"),
            std::string::npos);
  EXPECT_NE(
      error_of(vertex + "VERTEX_SE3:QUAT 1 0 0 0 0 0 0 1\nEDGE_SE3:QUAT 0 1 0 0 0 0 0 0 1 1e30 0 0 0 0 0 1 0 "
                        "0 0 0 1 0 0 0 1 0 0 1 0 1\n",
               3)
          .find("field 11 '1e30': information entry out"),
      std::string::npos);
  EXPECT_NE(error_of("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1e12 0 0 1 0 0 1 0 1\n", 3)
                .find("field 4"),
            std::string::npos);
  // The limits leave real magnitudes alone: a UTM northing and a heading of a few turns read.
  const PoseGraph graph = parse("VERTEX_SE2 0 500000 5300000 12.5\n");
  EXPECT_NEAR(graph.pose(0).translation().y(), 5300000.0, 1e-6);
}

TEST(G2oReader, FileWithoutVerticesOrEdgesIsAnErrorNamingIt) {
  try {
    parse("# only a comment\n\n   \n");
    ADD_FAILURE() << "no error";
  } catch (const G2oError& e) {
    EXPECT_NE(std::string(e.what()).find("test.g2o: no vertex or edge lines"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse(""), G2oError);
}

TEST(G2oReader, FifoOrDirectoryIsRefusedWithoutOpening) {
  const std::string fifo =
      std::filesystem::temp_directory_path() / ("topomap_g2o_fifo_" + std::to_string(::getpid()));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO for reading would block here until a writer came.
  try {
    read_g2o(fifo);
    ADD_FAILURE() << "no error";
  } catch (const G2oError& e) {
    EXPECT_NE(std::string(e.what()).find(fifo + ": cannot read the pose graph: it is a FIFO"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(fifo);
  EXPECT_THROW(read_g2o(std::filesystem::temp_directory_path().string()), G2oError);
}

}  // namespace
}  // namespace topomap::posegraph
