#include "posegraph/pose_graph.hpp"

#include <stdexcept>
#include <string>

#include "posegraph/information.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph {

namespace {

bool is_finite(const Eigen::Isometry3d& pose) {
  return pose.matrix().allFinite();
}

std::string edge_name(const Edge& edge) {
  return "edge " + std::to_string(edge.from) + " -> " + std::to_string(edge.to);
}

}  // namespace

void PoseGraph::add_node(NodeId id, const Eigen::Isometry3d& T_world_node, bool fixed) {
  if (has_node(id)) throw std::invalid_argument("node " + std::to_string(id) + " added twice");
  if (!is_finite(T_world_node)) {
    throw std::invalid_argument("node " + std::to_string(id) + " has a non-finite pose");
  }
  index_.emplace(id, nodes_.size());
  nodes_.push_back({id, Eigen::Isometry3d::Identity(), false});
  set_pose(id, T_world_node);
  set_fixed(id, fixed);
}

void PoseGraph::add_odometry_edge(NodeId from, NodeId to, const Eigen::Isometry3d& T_from_to,
                                  const Matrix6d& information) {
  add_edge({from, to, T_from_to, information, EdgeKind::kOdometry, RobustLoss::none()});
}

void PoseGraph::add_loop_edge(NodeId from, NodeId to, const Eigen::Isometry3d& T_from_to,
                              const Matrix6d& information, RobustLoss loss) {
  add_edge({from, to, T_from_to, information, EdgeKind::kLoop, loss});
}

void PoseGraph::add_edge(const Edge& edge) {
  if (!has_node(edge.from) || !has_node(edge.to)) {
    throw std::invalid_argument(edge_name(edge) + " joins a node that is not in the graph");
  }
  if (edge.from == edge.to) throw std::invalid_argument(edge_name(edge) + " joins a node to itself");
  if (!is_finite(edge.T_from_to)) {
    throw std::invalid_argument(edge_name(edge) + " has a non-finite measurement");
  }
  const std::string problem = dimension_ == Dimension::kSE2
                                  ? check_information(se2_information(edge.information))
                                  : check_information(edge.information);
  if (!problem.empty()) throw std::invalid_argument(edge_name(edge) + ": information matrix " + problem);
  if (edge.loss.type != RobustLoss::Type::kNone && !(edge.loss.scale > 0.0)) {
    throw std::invalid_argument(edge_name(edge) + ": robust loss scale must be positive");
  }
  edges_.push_back(edge);
  Edge& stored = edges_.back();
  if (stored.kind == EdgeKind::kOdometry) stored.loss = RobustLoss::none();
  if (dimension_ == Dimension::kSE2) {
    stored.T_from_to = project_to_plane(stored.T_from_to);
    stored.information = embed_se2_information(se2_information(stored.information));
  }
}

std::size_t PoseGraph::index_of(NodeId id) const {
  const auto found = index_.find(id);
  if (found == index_.end()) throw std::out_of_range("no node " + std::to_string(id) + " in the graph");
  return found->second;
}

const Eigen::Isometry3d& PoseGraph::pose(NodeId id) const {
  return nodes_[index_of(id)].T_world_node;
}

void PoseGraph::set_pose(NodeId id, const Eigen::Isometry3d& T_world_node) {
  Node& node = nodes_[index_of(id)];
  node.T_world_node = dimension_ == Dimension::kSE2 ? project_to_plane(T_world_node) : T_world_node;
}

void PoseGraph::set_fixed(NodeId id, bool fixed) {
  Node& node = nodes_[index_of(id)];
  if (node.fixed && !fixed) --fixed_count_;
  if (!node.fixed && fixed) ++fixed_count_;
  node.fixed = fixed;
}

bool PoseGraph::is_held(std::size_t node_index) const {
  return fixed_count_ == 0 ? node_index == 0 : nodes_.at(node_index).fixed;
}

}  // namespace topomap::posegraph
