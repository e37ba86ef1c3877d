#pragma once
/// \file
/// Edge errors and chi2 in g2o's convention, computed with Eigen alone (independently of the solver),
/// so that figures compare with published ones.

#include <Eigen/Core>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// g2o's error of an edge with measurement Z between nodes i (from) and j (to):
/// delta = Z^-1 (X_i^-1 X_j), e = [translation of delta (m); vec(q) of delta's rotation, q with w >= 0].
/// For SE(2) graphs e = [x, y, 0, 0, 0, yaw wrapped to (-pi, pi]] (g2o's EDGE_SE2 error in slots 0, 1, 5).
Vector6d edge_error(const PoseGraph& graph, const Edge& edge);

/// e^T Omega e for one edge.
double edge_chi2(const PoseGraph& graph, const Edge& edge);

/// The robust loss rho applied to an edge's chi2 s (identity for RobustLoss::Type::kNone).
double robust_loss(const RobustLoss& loss, double s);

/// g2o's chi2 of the graph: the sum over edges of e^T Omega e, no robust loss applied.
double chi2(const PoseGraph& graph);

/// The objective the solver minimises, in chi2 units: the sum over edges of rho(e^T Omega e).
/// Equal to chi2() when no edge has a robust loss.
double robust_objective(const PoseGraph& graph);

}  // namespace topomap::posegraph
