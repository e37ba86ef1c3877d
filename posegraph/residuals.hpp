#pragma once
/// \file
/// Internal to posegraph/ (included by its .cpp files only): the Ceres cost and loss of an edge.
/// Ceres is only forward-declared here so that no public header pulls it in.

#include "posegraph/pose_graph.hpp"

namespace ceres {
class CostFunction;
class LossFunction;
}  // namespace ceres

namespace topomap::posegraph::internal {

/// Residual W e with e g2o's SE(3) error (posegraph/edge_error.hpp) and W the upper factor of the
/// information. Parameter blocks: p_world_from (3), q_world_from (4, Eigen order x y z w),
/// p_world_to (3), q_world_to (4). Half the squared residual is half the edge's chi2.
ceres::CostFunction* make_se3_cost(const Edge& edge);

/// Residual W e with e g2o's SE(2) error [x, y, wrapped yaw]. Parameter blocks: (x, y, yaw) of the
/// `from` node and of the `to` node, world frame, metres and radians.
ceres::CostFunction* make_se2_cost(const Edge& edge);

/// The Ceres loss for `loss`, or nullptr for none. Ceres applies rho to the squared residual, which is
/// the edge's chi2, so the scale keeps its meaning in whitened units.
ceres::LossFunction* make_loss(const RobustLoss& loss);

}  // namespace topomap::posegraph::internal
