#pragma once
/// \file
/// The odometry chain of a pose graph as the pairwise loop-consistency test (posegraph/consistency_gate.hpp)
/// needs it: poses P_p obtained by composing the odometry edges between consecutive nodes (no loop
/// enters), and the first-order covariance of the relative pose P_x^-1 P_y of any two nodes of one
/// unbroken stretch of the chain in O(1), from prefix sums of each step's covariance moved to the world
/// frame of the chain. Perturbations xi = [rho (m); theta (rad)] act on the right, T exp(xi).

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "posegraph/edge_error.hpp"
#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

/// Ad(T) for right perturbations: T exp(xi) = exp(Ad(T) xi) T, Ad = [[R, [t]x R], [0, R]].
Matrix6d adjoint(const Eigen::Isometry3d& T);

/// The covariance of an edge's perturbation xi in its measurement's frame (Z exp(xi)), from its
/// information over g2o's error [t; vec(q)] (vec(q) = theta / 2 to first order; for SE(2) the yaw slot 5 is
/// the angle itself and slots 2-4 are 0). Eigenvalues of the information below 1e-12 of its largest
/// are raised to that, so that a singular information is a very large, not an infinite, variance.
Matrix6d edge_covariance(const Edge& edge, Dimension dimension);

/// The perturbation xi of a transform close to the identity: [translation; rotation vector].
Vector6d log_near_identity(const Eigen::Isometry3d& T);

/// Factors on the variances of the translation and the rotation parts of every edge's covariance (the
/// covariance becomes D C D, D = diag(sqrt(translation) I, sqrt(rotation) I)): real graphs misstate the
/// two by different amounts (docs/algorithm.md), and the consistency gate fits both.
struct CovarianceScale {
  double translation = 1.0;
  double rotation = 1.0;
};

/// D C D for the scale's D.
Matrix6d scaled(const Matrix6d& covariance, const CovarianceScale& scale);

class OdometryChain {
 public:
  /// Node p and p + 1 of graph.nodes() are chained when an odometry edge joins them (either direction;
  /// the first such edge). Where none does the chain breaks, and a new stretch starts at the identity.
  explicit OdometryChain(const PoseGraph& graph);

  std::size_t size() const { return poses_.size(); }
  /// The stretch node p lies in (0, 1, ...); relative poses exist only inside one stretch.
  std::size_t stretch(std::size_t p) const { return stretch_[p]; }
  bool same_stretch(std::size_t p, std::size_t q) const { return stretch_[p] == stretch_[q]; }
  /// Odometry steps between nodes p and q (|p - q|).
  static std::size_t steps(std::size_t p, std::size_t q) { return p > q ? p - q : q - p; }
  /// P_p^-1 P_q, the pose of node q in node p's frame along the chain.
  Eigen::Isometry3d relative(std::size_t p, std::size_t q) const { return poses_[p].inverse() * poses_[q]; }
  /// The covariance of relative(p, q)'s right perturbation (in node q's frame): the sum over the steps
  /// between p and q of each step's covariance, moved to q by first-order propagation (exact for
  /// independent steps to first order). Same stretch required.
  Matrix6d relative_covariance(std::size_t p, std::size_t q, const CovarianceScale& scale = {}) const;

 private:
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<std::size_t> stretch_;
  /// prefix_[part][p]: the sum over steps k < p of the stretch of Ad(P_{k+1}) Sigma_k Ad(P_{k+1})^T, the
  /// steps' covariances as left (world-frame) perturbations of every later node, kept apart for Sigma's
  /// translation block (part 0), rotation block (1) and cross blocks (2), which scale differently.
  std::vector<Matrix6d> prefix_[3];
};

}  // namespace topomap::posegraph
