// libFuzzer target: posegraph::parse_g2o (g2o pose-graph files), through its stream overload.
// posegraph::G2oError is the documented answer to a malformed file; anything else is a finding. A graph
// that reads must be consistent, and must read back the same after write_g2o.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "posegraph/g2o_error.hpp"
#include "posegraph/g2o_reader.hpp"
#include "posegraph/g2o_writer.hpp"
#include "tests/fuzz/check.hpp"

namespace {

namespace pg = topomap::posegraph;
using topomap::fuzz::require;
using topomap::fuzz::require_finite;

/// Nodes finite, edges between distinct existing nodes with finite symmetric information.
void check_graph(const pg::PoseGraph& graph) {
  for (const pg::Node& node : graph.nodes()) require_finite(node.T_world_node.matrix());
  for (const pg::Edge& edge : graph.edges()) {
    require(graph.has_node(edge.from) && graph.has_node(edge.to) && edge.from != edge.to);
    require_finite(edge.T_from_to.matrix());
    require_finite(edge.information);
    require(edge.information == edge.information.transpose());
  }
}

/// What the writer makes of a graph the reader accepted must read again, to the same counts.
void check_round_trip(const pg::PoseGraph& graph) {
  std::stringstream text;
  pg::write_g2o(text, graph);
  try {
    const pg::PoseGraph again = pg::parse_g2o(text, "rewritten.g2o");
    require(again.nodes().size() == graph.nodes().size());
    require(again.edges().size() == graph.edges().size());
    require(again.dimension() == graph.dimension());
  } catch (const pg::G2oError&) {
    require(false);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const pg::PoseGraph graph = pg::parse_g2o(in, "fuzz.g2o");
    check_graph(graph);
    check_round_trip(graph);
  } catch (const pg::G2oError&) {
    // A malformed file, reported as documented.
  }
  return 0;
}
