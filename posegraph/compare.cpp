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

}  // namespace

PoseDistance pose_distance(const PoseGraph& a, const PoseGraph& b, bool align) {
  std::vector<NodeId> shared;
  for (const Node& node : a.nodes()) {
    if (b.has_node(node.id)) shared.push_back(node.id);
  }
  if (shared.empty() || (align && shared.size() < 3)) {
    throw std::invalid_argument("the two graphs share too few nodes to compare");
  }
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
