#include "posegraph/g2o_writer.hpp"

#include <limits>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "posegraph/components.hpp"
#include "posegraph/g2o_error.hpp"
#include "posegraph/information.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph {

namespace {

void write_se3_pose(std::ostream& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d& t = pose.translation();
  out << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' '
      << q.w();
}

void write_se2_pose(std::ostream& out, const Eigen::Isometry3d& pose) {
  out << pose.translation().x() << ' ' << pose.translation().y() << ' ' << yaw_of(pose);
}

template <typename Matrix>
void write_upper_triangle(std::ostream& out, const Matrix& m) {
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = r; c < m.cols(); ++c) out << ' ' << m(r, c);
  }
}

}  // namespace

void write_g2o(std::ostream& out, const PoseGraph& graph) {
  const bool is_se2 = graph.dimension() == Dimension::kSE2;
  out.precision(std::numeric_limits<double>::max_digits10);
  for (const Node& node : graph.nodes()) {
    out << (is_se2 ? "VERTEX_SE2 " : "VERTEX_SE3:QUAT ") << node.id << ' ';
    is_se2 ? write_se2_pose(out, node.T_world_node) : write_se3_pose(out, node.T_world_node);
    out << '\n';
  }
  // The solver's gauge (one held node per connected component), so that the file solves the same way.
  const std::vector<bool> held = gauge_nodes(graph);
  for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
    if (held[i]) out << "FIX " << graph.nodes()[i].id << '\n';
  }
  for (const Edge& edge : graph.edges()) {
    out << (is_se2 ? "EDGE_SE2 " : "EDGE_SE3:QUAT ") << edge.from << ' ' << edge.to << ' ';
    if (is_se2) {
      write_se2_pose(out, edge.T_from_to);
      write_upper_triangle(out, se2_information(edge.information));
    } else {
      write_se3_pose(out, edge.T_from_to);
      write_upper_triangle(out, edge.information);
    }
    out << '\n';
  }
}

void write_g2o(const std::string& path, const PoseGraph& graph) {
  std::ostringstream text;
  write_g2o(text, graph);
  try {
    io::write_file_atomically(path, text.str());
  } catch (const io::IoError& e) {
    throw G2oError(path, e);
  }
}

}  // namespace topomap::posegraph
