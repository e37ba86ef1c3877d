#include "posegraph/g2o_reader.hpp"

#include <fstream>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "posegraph/g2o_error.hpp"
#include "posegraph/g2o_line.hpp"
#include "posegraph/information.hpp"
#include "posegraph/initialise.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph {

namespace {

template <typename T>
struct AtLine {
  T value;
  std::size_t line;
};

/// The lines of a file, parsed but not yet checked against each other.
struct Records {
  std::optional<Dimension> dimension;
  std::vector<AtLine<Node>> vertices;
  std::vector<AtLine<Edge>> edges;
  std::vector<AtLine<NodeId>> fixes;
};

void set_dimension(Records& records, Dimension dimension, const G2oLine& line) {
  if (records.dimension && *records.dimension != dimension) {
    throw line.error("SE(2) and SE(3) lines are mixed in one file");
  }
  records.dimension = dimension;
}

void read_line(const G2oLine& line, const G2oReadOptions& options, Records& records) {
  const std::string& tag = line.tag();
  if (tag == "VERTEX_SE3:QUAT" || tag == "VERTEX_SE2") {
    const bool is_se3 = tag == "VERTEX_SE3:QUAT";
    line.expect_values(is_se3 ? 8 : 4);
    set_dimension(records, is_se3 ? Dimension::kSE3 : Dimension::kSE2, line);
    records.vertices.push_back(
        {{line.id(1), is_se3 ? line.se3_pose(2) : line.se2_pose(2), false}, line.number()});
  } else if (tag == "EDGE_SE3:QUAT" || tag == "EDGE_SE2") {
    const bool is_se3 = tag == "EDGE_SE3:QUAT";
    line.expect_values(is_se3 ? 30 : 11);
    set_dimension(records, is_se3 ? Dimension::kSE3 : Dimension::kSE2, line);
    Edge edge;
    edge.from = line.id(1);
    edge.to = line.id(2);
    edge.T_from_to = is_se3 ? line.se3_pose(3) : line.se2_pose(3);
    edge.information = is_se3 ? line.upper_triangle<6>(10) : embed_se2_information(line.upper_triangle<3>(6));
    // No id follows the largest one, and from + 1 would overflow there.
    const bool to_next = edge.from < std::numeric_limits<NodeId>::max() && edge.to == edge.from + 1;
    edge.kind = to_next ? EdgeKind::kOdometry : EdgeKind::kLoop;
    edge.loss = edge.kind == EdgeKind::kLoop ? options.loop_loss : RobustLoss::none();
    records.edges.push_back({edge, line.number()});
  } else if (tag == "FIX") {
    if (line.size() < 2) throw line.error("FIX needs at least one vertex id");
    for (std::size_t k = 1; k < line.size(); ++k) records.fixes.push_back({line.id(k), line.number()});
  } else {
    throw line.error("unsupported line type '" + tag +
                     "' (expected VERTEX_SE3:QUAT, EDGE_SE3:QUAT, VERTEX_SE2, EDGE_SE2 or FIX)");
  }
}

/// Vertices for a file that has none, by chaining the edges.
void add_chained_vertices(const Records& records, const std::string& name, PoseGraph& graph) {
  std::vector<Edge> edges;
  for (const auto& edge : records.edges) edges.push_back(edge.value);
  try {
    for (const auto& [id, pose] : chain_edges(edges)) graph.add_node(id, pose);
  } catch (const std::invalid_argument& e) {
    throw G2oError(name,
                   std::string("no vertex lines, and initialising by chaining edges failed: ") + e.what());
  }
}

PoseGraph build_graph(const Records& records, const std::string& name) {
  PoseGraph graph(records.dimension.value_or(Dimension::kSE3));
  for (const auto& vertex : records.vertices) {
    if (graph.has_node(vertex.value.id)) {
      throw G2oError(name, vertex.line, "vertex " + std::to_string(vertex.value.id) + " defined twice");
    }
    graph.add_node(vertex.value.id, vertex.value.T_world_node);
  }
  if (records.vertices.empty()) add_chained_vertices(records, name, graph);
  for (const auto& edge : records.edges) {
    try {
      graph.add_edge(edge.value);
    } catch (const std::invalid_argument& e) {
      throw G2oError(name, edge.line, e.what());
    }
  }
  for (const auto& fix : records.fixes) {
    if (!graph.has_node(fix.value)) {
      throw G2oError(name, fix.line,
                     "FIX names vertex " + std::to_string(fix.value) + ", which does not exist");
    }
    graph.set_fixed(fix.value, true);
  }
  return graph;
}

}  // namespace

PoseGraph parse_g2o(std::istream& in, const std::string& name, const G2oReadOptions& options) {
  Records records;
  std::string text;
  for (std::size_t number = 1; std::getline(in, text); ++number) {
    const G2oLine line(text, name, number);
    if (!line.empty()) read_line(line, options, records);
  }
  if (in.bad()) throw G2oError(name, "read error");
  if (records.vertices.empty() && records.edges.empty()) {
    throw G2oError(name, "no vertex or edge lines: the file holds no pose graph");
  }
  return build_graph(records, name);
}

PoseGraph read_g2o(const std::string& path, const G2oReadOptions& options) {
  // By stat, before open: opening a FIFO for reading would block until a writer comes.
  try {
    io::require_regular_file(path, "pose graph");
  } catch (const io::IoError& e) {
    throw G2oError(path, e);
  }
  std::ifstream in(path);
  if (!in) throw G2oError(path, "cannot open for reading");
  return parse_g2o(in, path, options);
}

}  // namespace topomap::posegraph
