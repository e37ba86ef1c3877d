#include "posegraph/compare.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "posegraph/edge_error.hpp"

namespace topomap::posegraph {

namespace {

/// The rigid T_a_b minimising the squared distances of b's positions, moved by it, to a's.
Eigen::Isometry3d align_positions(const PoseGraph& a, const PoseGraph& b, const std::vector<NodeId>& ids) {
  Eigen::Matrix3Xd from(3, ids.size()), to(3, ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    from.col(static_cast<Eigen::Index>(k)) = b.pose(ids[k]).translation();
    to.col(static_cast<Eigen::Index>(k)) = a.pose(ids[k]).translation();
  }
  return Eigen::Isometry3d(Eigen::umeyama(from, to, false));
}

const char* dimension_name(const PoseGraph& graph) {
  return graph.dimension() == Dimension::kSE2 ? "SE(2)" : "SE(3)";
}

/// A node of `a` that `b` lacks, if any.
const Node* first_missing(const PoseGraph& a, const PoseGraph& b) {
  for (const Node& node : a.nodes()) {
    if (!b.has_node(node.id)) return &node;
  }
  return nullptr;
}

}  // namespace

std::string comparability_problem(const PoseGraph& a, const PoseGraph& b, const std::string& name_a,
                                  const std::string& name_b) {
  if (a.dimension() != b.dimension()) {
    return name_a + " is an " + dimension_name(a) + " graph and " + name_b + " an " + dimension_name(b) +
           " graph";
  }
  const std::string counts = " (" + name_a + " has " + std::to_string(a.nodes().size()) + " nodes, " +
                             name_b + " " + std::to_string(b.nodes().size()) + ")";
  if (const Node* missing = first_missing(a, b)) {
    return "node " + std::to_string(missing->id) + " of " + name_a + " is not in " + name_b + counts;
  }
  if (const Node* missing = first_missing(b, a)) {
    return "node " + std::to_string(missing->id) + " of " + name_b + " is not in " + name_a + counts;
  }
  if (a.nodes().empty()) return "both graphs are empty";
  return "";
}

PoseDistance pose_distance(const PoseGraph& a, const PoseGraph& b, bool align) {
  const std::string problem = comparability_problem(a, b);
  if (!problem.empty()) throw std::invalid_argument("cannot compare the graphs: " + problem);
  std::vector<NodeId> shared;
  for (const Node& node : a.nodes()) shared.push_back(node.id);
  if (align && shared.size() < 3) throw std::invalid_argument("aligning two graphs needs 3 nodes or more");
  const Eigen::Isometry3d T_a_b = align ? align_positions(a, b, shared) : Eigen::Isometry3d::Identity();
  PoseDistance distance;
  distance.aligned = align;
  double translation_squares = 0.0, rotation_squares = 0.0;
  for (const NodeId id : shared) {
    const Eigen::Isometry3d pose_b = T_a_b * b.pose(id);
    const Eigen::Isometry3d& pose_a = a.pose(id);
    const double translation = (pose_a.translation() - pose_b.translation()).norm();
    const double rotation = Eigen::AngleAxisd(pose_a.linear().transpose() * pose_b.linear()).angle();
    translation_squares += translation * translation;
    rotation_squares += rotation * rotation;
    distance.max_translation = std::max(distance.max_translation, translation);
    distance.max_rotation = std::max(distance.max_rotation, rotation);
  }
  distance.nodes = shared.size();
  distance.rms_translation = std::sqrt(translation_squares / static_cast<double>(distance.nodes));
  distance.rms_rotation = std::sqrt(rotation_squares / static_cast<double>(distance.nodes));
  return distance;
}

double chi2_with_poses_of(const PoseGraph& graph, const PoseGraph& poses) {
  PoseGraph moved = graph;
  for (const Node& node : graph.nodes()) {
    if (poses.has_node(node.id)) moved.set_pose(node.id, poses.pose(node.id));
  }
  return chi2(moved);
}

}  // namespace topomap::posegraph
