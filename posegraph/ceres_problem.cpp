#include "posegraph/ceres_problem.hpp"

#include <ceres/manifold.h>
#include <ceres/problem.h>

#include <Eigen/Geometry>

#include "posegraph/components.hpp"
#include "posegraph/residuals.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph::internal {

CeresProblem::CeresProblem(const PoseGraph& graph, const std::vector<bool>& use_edge, bool with_losses)
    : graph_(graph),
      states_(graph.nodes().size()),
      quaternion_manifold_(std::make_unique<ceres::EigenQuaternionManifold>()) {
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // one manifold shared by all
  problem_ = std::make_unique<ceres::Problem>(problem_options);
  for (std::size_t i = 0; i < states_.size(); ++i) load(i);
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    if (use_edge.empty() || use_edge[k]) add_residual(graph.edges()[k], with_losses);
  }
  // One held node per connected component of the edges used (posegraph/components.hpp): a part that
  // only rejected loops joined to the rest is held where the first solve left it.
  const std::vector<bool> held = gauge_nodes(graph, use_edge);
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (held[i]) hold(i);
  }
}

CeresProblem::~CeresProblem() = default;

void CeresProblem::write_back(PoseGraph& graph) const {
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const NodeState& s = states_[i];
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (graph.dimension() == Dimension::kSE2) {
      pose = planar_pose(s.position[0], s.position[1], s.position[2]);
    } else {
      pose.linear() = Eigen::Quaterniond(s.quaternion).normalized().toRotationMatrix();
      pose.translation() = Eigen::Vector3d(s.position);
    }
    graph.set_pose(graph.nodes()[i].id, pose);
  }
}

void CeresProblem::load(std::size_t node_index) {
  const Eigen::Isometry3d& pose = graph_.nodes()[node_index].T_world_node;
  NodeState& s = states_[node_index];
  Eigen::Map<Eigen::Vector3d>(s.position) = pose.translation();
  if (graph_.dimension() == Dimension::kSE2) s.position[2] = yaw_of(pose);
  Eigen::Map<Eigen::Quaterniond>(s.quaternion) = Eigen::Quaterniond(pose.linear()).normalized();
}

void CeresProblem::add_residual(const Edge& edge, bool with_loss) {
  NodeState& from = states_[graph_.index_of(edge.from)];
  NodeState& to = states_[graph_.index_of(edge.to)];
  ceres::LossFunction* loss = with_loss ? make_loss(edge.loss) : nullptr;
  if (graph_.dimension() == Dimension::kSE2) {
    problem_->AddResidualBlock(make_se2_cost(edge), loss, from.position, to.position);
    return;
  }
  problem_->AddResidualBlock(make_se3_cost(edge), loss, from.position, from.quaternion, to.position,
                             to.quaternion);
  problem_->SetManifold(from.quaternion, quaternion_manifold_.get());
  problem_->SetManifold(to.quaternion, quaternion_manifold_.get());
}

void CeresProblem::hold(std::size_t node_index) {
  NodeState& s = states_[node_index];
  if (problem_->HasParameterBlock(s.position)) problem_->SetParameterBlockConstant(s.position);
  if (problem_->HasParameterBlock(s.quaternion)) problem_->SetParameterBlockConstant(s.quaternion);
}

}  // namespace topomap::posegraph::internal
