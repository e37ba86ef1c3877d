#pragma once
/// \file
/// The cycle tests of the pairwise-consistency loop gate (posegraph/consistency_gate.hpp): a loop against
/// the odometry chain between its ends, and two loops against each other through the chain between
/// their ends, each as a Mahalanobis distance (chi2) with the first-order covariance of the cycle.

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "posegraph/odometry_chain.hpp"
#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

/// A loop edge with its ends as positions in graph.nodes(), turned so that a < b (the measurement and
/// covariance inverted with it): Z is the pose of node b in node a's frame.
struct LoopEnds {
  std::size_t edge = 0;  ///< index into graph.edges()
  std::size_t a = 0, b = 0;
  Eigen::Isometry3d Z = Eigen::Isometry3d::Identity();
  Matrix6d covariance = Matrix6d::Zero();  ///< of Z's right perturbation, Z exp(xi)
  /// Ad(Z): Z^-1's right perturbation has covariance Ad(Z) C Ad(Z)^T.
  Matrix6d adjoint_Z = Matrix6d::Identity();
};

/// A cycle's perturbation delta (its log; zero for a consistent cycle) and first-order covariance S.
struct Cycle {
  Vector6d delta = Vector6d::Zero();
  Matrix6d S = Matrix6d::Identity();
  bool testable = false;  ///< false when the ends lie in different stretches of the chain
};

/// delta^T S^-1 delta over the slots the dimension uses (SE(2): x, y, yaw); infinite when not testable.
double cycle_chi2(const Cycle& cycle, Dimension dimension);
/// The same over the rotation slots alone (SE(3): 3-5; SE(2): 5). The rotation block of S depends on
/// the rotation parts of the covariances alone, so it scales with CovarianceScale::rotation alone.
double rotation_chi2(const Cycle& cycle, Dimension dimension);

/// Every loop edge of the graph (EdgeKind::kLoop) whose ends are distinct nodes, in edge order.
std::vector<LoopEnds> loop_ends(const PoseGraph& graph);

/// chi2 of the cycle Z^-1 * P_a^-1 P_b: the loop against the chain between its ends (covariance: the
/// loop's plus the chain's). Infinite when the ends lie in different stretches of the chain (untestable
/// is reported by the caller, not by this value).
Cycle loop_chain_cycle(const OdometryChain& chain, const LoopEnds& loop, const CovarianceScale& scale = {});
double loop_chain_chi2(const OdometryChain& chain, const LoopEnds& loop, Dimension dimension,
                       const CovarianceScale& scale = {});

/// chi2 of the cycle Z_i^-1 * T(a_i -> a_j) * Z_j * T(b_j -> b_i), T along the chain: the covariance is
/// the sum of the four factors' covariances moved to the cycle's end frame (first order); the two chain
/// parts are taken as independent even where their steps overlap. Needs a_i, a_j and b_i, b_j in one
/// stretch each.
Cycle loop_pair_cycle(const OdometryChain& chain, const LoopEnds& i, const LoopEnds& j,
                      const CovarianceScale& scale = {});
double loop_pair_chi2(const OdometryChain& chain, const LoopEnds& i, const LoopEnds& j, Dimension dimension,
                      const CovarianceScale& scale = {});

}  // namespace topomap::posegraph
