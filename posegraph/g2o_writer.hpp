#pragma once
/// \file
/// Writing a pose graph as a g2o file (the formats of posegraph/g2o_reader.hpp), so that it reads back
/// to the same graph: vertices in node order, then FIX for the gauge nodes (posegraph/components.hpp),
/// then the edges.

#include <ostream>
#include <string>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

/// Writes with 17 significant digits (round-trips doubles). SE(2) graphs use VERTEX_SE2 and EDGE_SE2.
/// The file is replaced atomically (io::write_file_atomically): on any failure (full disk, missing
/// folder) the previous file is left byte-identical and G2oError names the file.
void write_g2o(const std::string& path, const PoseGraph& graph);

void write_g2o(std::ostream& out, const PoseGraph& graph);

}  // namespace topomap::posegraph
