#include "posegraph/edge_error.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "posegraph/se2.hpp"

namespace topomap::posegraph {

Vector6d edge_error(const PoseGraph& graph, const Edge& edge) {
  const Eigen::Isometry3d& T_world_from = graph.pose(edge.from);
  const Eigen::Isometry3d& T_world_to = graph.pose(edge.to);
  const Eigen::Isometry3d delta = edge.T_from_to.inverse() * (T_world_from.inverse() * T_world_to);
  Vector6d error = Vector6d::Zero();
  error.head<3>() = delta.translation();
  if (graph.dimension() == Dimension::kSE2) {
    error(2) = 0.0;
    error(5) = yaw_of(delta);
    return error;
  }
  Eigen::Quaterniond q(delta.linear());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  error.tail<3>() = q.vec();
  return error;
}

double edge_chi2(const PoseGraph& graph, const Edge& edge) {
  const Vector6d error = edge_error(graph, edge);
  return error.dot(edge.information * error);
}

double robust_loss(const RobustLoss& loss, double s) {
  const double b = loss.scale * loss.scale;
  switch (loss.type) {
    case RobustLoss::Type::kHuber:
      return s <= b ? s : 2.0 * loss.scale * std::sqrt(s) - b;
    case RobustLoss::Type::kCauchy:
      return b * std::log1p(s / b);
    case RobustLoss::Type::kNone:
      break;
  }
  return s;
}

double chi2(const PoseGraph& graph) {
  double sum = 0.0;
  for (const Edge& edge : graph.edges()) sum += edge_chi2(graph, edge);
  return sum;
}

double robust_objective(const PoseGraph& graph) {
  double sum = 0.0;
  for (const Edge& edge : graph.edges()) sum += robust_loss(edge.loss, edge_chi2(graph, edge));
  return sum;
}

}  // namespace topomap::posegraph
