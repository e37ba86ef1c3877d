#include "posegraph/g2o_writer.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "posegraph/g2o_error.hpp"
#include "posegraph/g2o_reader.hpp"
#include "posegraph/information.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph {
namespace {

PoseGraph round_trip(const PoseGraph& graph) {
  std::stringstream text;
  write_g2o(text, graph);
  return parse_g2o(text, "round-trip");
}

void expect_same(const PoseGraph& a, const PoseGraph& b) {
  ASSERT_EQ(a.dimension(), b.dimension());
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (std::size_t i = 0; i < a.nodes().size(); ++i) {
    EXPECT_EQ(a.nodes()[i].id, b.nodes()[i].id);
    EXPECT_TRUE(a.nodes()[i].T_world_node.isApprox(b.nodes()[i].T_world_node, 1e-14));
    EXPECT_EQ(a.is_held(i), b.is_held(i));
  }
  ASSERT_EQ(a.edges().size(), b.edges().size());
  for (std::size_t i = 0; i < a.edges().size(); ++i) {
    EXPECT_EQ(a.edges()[i].from, b.edges()[i].from);
    EXPECT_EQ(a.edges()[i].to, b.edges()[i].to);
    EXPECT_TRUE(a.edges()[i].T_from_to.isApprox(b.edges()[i].T_from_to, 1e-14));
    EXPECT_EQ(a.edges()[i].information, b.edges()[i].information);
  }
}

TEST(G2oWriter, Se3RoundTripsExactly) {
  PoseGraph graph;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -2.0 / 3.0, 1e-7);
  graph.add_node(4, Eigen::Isometry3d::Identity());
  graph.add_node(9, T);
  Matrix6d omega = Matrix6d::Identity() * 3.0;
  omega(1, 4) = omega(4, 1) = 1.0 / 3.0;
  graph.add_odometry_edge(4, 9, T, omega);
  graph.set_fixed(9, true);
  expect_same(graph, round_trip(graph));
}

TEST(G2oWriter, Se2RoundTripsAndWritesSe2Lines) {
  PoseGraph graph(Dimension::kSE2);
  graph.add_node(0, planar_pose(0, 0, 0));
  graph.add_node(1, planar_pose(1.0 / 3.0, 2, -3.0));
  Eigen::Matrix3d omega;
  omega << 10, 1, 2, 1, 20, 3, 2, 3, 30;
  graph.add_loop_edge(1, 0, planar_pose(0.5, 0.25, 1.0), embed_se2_information(omega), RobustLoss::none());
  std::stringstream text;
  write_g2o(text, graph);
  EXPECT_NE(text.str().find("VERTEX_SE2 1 "), std::string::npos);
  EXPECT_NE(text.str().find("EDGE_SE2 1 0 "), std::string::npos);
  EXPECT_NE(text.str().find("FIX 0\n"), std::string::npos);
  expect_same(graph, round_trip(graph));
}

TEST(G2oWriter, UnwritablePathIsAnError) {
  EXPECT_THROW(write_g2o("/nonexistent/dir/out.g2o", PoseGraph()), G2oError);
}

}  // namespace
}  // namespace topomap::posegraph

namespace topomap::posegraph {
namespace {

// Issue 12: a failed write leaves the previous file byte-identical (the writer goes through
// io::write_file_atomically). The failure here: the target is a directory, so the final rename fails
// after the whole text has been written to the temporary file.
TEST(G2oWriter, FailedWriteLeavesThePreviousFileAndNoTemporary) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("topomap_g2o_writer_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "taken" / "inside");
  PoseGraph graph;
  graph.add_node(0, Eigen::Isometry3d::Identity());
  EXPECT_THROW(write_g2o((dir / "taken").string(), graph), G2oError);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "taken" / "inside"));
  const std::string previous = (dir / "previous.g2o").string();
  std::ofstream(previous) << "previous\n";
  EXPECT_THROW(write_g2o((dir / "missing" / "out.g2o").string(), graph), G2oError);
  write_g2o(previous, graph);  // a successful write replaces it whole
  std::ifstream in(previous);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.rfind("VERTEX_SE3:QUAT 0 ", 0), 0u);
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) entries += entry.exists() ? 1 : 0;
  EXPECT_EQ(entries, 2u) << "a temporary file was left behind";
  std::filesystem::remove_all(dir);
}

// Each connected component's gauge is written as FIX, so that the file solves with the same gauge.
TEST(G2oWriter, WritesTheGaugeOfEachComponent) {
  PoseGraph graph(Dimension::kSE2);
  for (int i = 0; i < 4; ++i) graph.add_node(i, planar_pose(i, 0, 0));
  graph.add_odometry_edge(0, 1, planar_pose(1, 0, 0), Matrix6d::Identity());
  graph.add_odometry_edge(2, 3, planar_pose(1, 0, 0), Matrix6d::Identity());
  std::stringstream text;
  write_g2o(text, graph);
  EXPECT_NE(text.str().find("FIX 0\nFIX 2\n"), std::string::npos) << text.str();
}

}  // namespace
}  // namespace topomap::posegraph
