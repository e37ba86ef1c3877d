#pragma once
/// \file
/// Reading g2o pose-graph files: VERTEX_SE3:QUAT, EDGE_SE3:QUAT, VERTEX_SE2, EDGE_SE2 and FIX lines
/// (blank lines and lines starting with '#' are skipped).
///
/// Line formats (g2o's): `VERTEX_SE3:QUAT id x y z qx qy qz qw`,
/// `EDGE_SE3:QUAT i j x y z qx qy qz qw` + the 21 upper-triangular entries of the 6x6 information,
/// row by row; `VERTEX_SE2 id x y theta`, `EDGE_SE2 i j dx dy dtheta` + 6 upper-triangular entries;
/// `FIX id...`. Vertex poses are T_world_node, edge measurements T_i_j.

#include <istream>
#include <string>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

struct G2oReadOptions {
  /// The loss given to loop edges. g2o files do not say which edges are loops: an edge i -> i + 1 is
  /// taken as odometry, every other edge as a loop.
  RobustLoss loop_loss = RobustLoss::none();
};

/// Reads a g2o file. A file without vertex lines gets its poses by chaining its edges
/// (posegraph/initialise.hpp). Without FIX lines the first vertex is the gauge.
/// Throws G2oError naming the file and line for anything malformed: an unknown tag, a wrong count of
/// values, a value that is not a finite number, a zero quaternion, a bad information matrix, a
/// duplicate vertex, an edge or FIX naming a missing vertex, SE(2) and SE(3) lines mixed, a number past
/// the limits of g2o_line.cpp (|position| <= 1e9 m, |angle| <= 1e4 rad, |information| <= 1e18), and a file
/// with no vertex or edge line at all. A path that is not a regular file (a FIFO, a directory, a device)
/// is a G2oError too, found by stat() without opening it (a FIFO would block the open).
PoseGraph read_g2o(const std::string& path, const G2oReadOptions& options = {});

/// The same from a stream; `name` stands for the file in error messages.
PoseGraph parse_g2o(std::istream& in, const std::string& name, const G2oReadOptions& options = {});

}  // namespace topomap::posegraph
