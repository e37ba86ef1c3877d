#include "posegraph/odometry_chain.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace topomap::posegraph {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// Relative floor of an information eigenvalue (see edge_covariance).
constexpr double kMinInformationRatio = 1e-12;

/// Inverse of a symmetric positive semi-definite matrix with its eigenvalues floored.
template <int N>
Eigen::Matrix<double, N, N> floored_inverse(const Eigen::Matrix<double, N, N>& information) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eigen(information);
  Eigen::Matrix<double, N, 1> values = eigen.eigenvalues();
  const double floor = std::max(values.maxCoeff(), 1e-300) * kMinInformationRatio;
  for (int i = 0; i < N; ++i) values(i) = 1.0 / std::max(values(i), floor);
  return eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace

Matrix6d adjoint(const Eigen::Isometry3d& T) {
  Matrix6d ad = Matrix6d::Zero();
  const Eigen::Matrix3d R = T.linear();
  ad.topLeftCorner<3, 3>() = R;
  ad.topRightCorner<3, 3>() = skew(T.translation()) * R;
  ad.bottomRightCorner<3, 3>() = R;
  return ad;
}

Matrix6d edge_covariance(const Edge& edge, Dimension dimension) {
  Matrix6d covariance = Matrix6d::Zero();
  if (dimension == Dimension::kSE2) {
    // x, y and the yaw angle itself (slots 0, 1, 5).
    const int slot[3] = {0, 1, 5};
    Eigen::Matrix3d information;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) information(r, c) = edge.information(slot[r], slot[c]);
    }
    const Eigen::Matrix3d inverse = floored_inverse<3>(information);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) covariance(slot[r], slot[c]) = inverse(r, c);
    }
    return covariance;
  }
  // theta = 2 vec(q) to first order: the rotation rows of the error's covariance scale by 2.
  Vector6d to_theta;
  to_theta << 1, 1, 1, 2, 2, 2;
  return to_theta.asDiagonal() * floored_inverse<6>(edge.information) * to_theta.asDiagonal();
}

Matrix6d scaled(const Matrix6d& covariance, const CovarianceScale& scale) {
  Vector6d d;
  const double t = std::sqrt(scale.translation), r = std::sqrt(scale.rotation);
  d << t, t, t, r, r, r;
  return d.asDiagonal() * covariance * d.asDiagonal();
}

Vector6d log_near_identity(const Eigen::Isometry3d& T) {
  Vector6d xi;
  xi.head<3>() = T.translation();
  const Eigen::AngleAxisd rotation(T.linear());
  xi.tail<3>() = rotation.angle() * rotation.axis();
  return xi;
}

OdometryChain::OdometryChain(const PoseGraph& graph)
    : poses_(graph.nodes().size(), Eigen::Isometry3d::Identity()), stretch_(graph.nodes().size(), 0) {
  for (std::vector<Matrix6d>& part : prefix_) part.assign(graph.nodes().size(), Matrix6d::Zero());
  const std::size_t n = graph.nodes().size();
  // step[p]: the odometry edge between node p and p + 1, and whether it runs p + 1 -> p.
  std::vector<const Edge*> step(n, nullptr);
  std::vector<bool> reversed(n, false);
  for (const Edge& edge : graph.edges()) {
    if (edge.kind != EdgeKind::kOdometry) continue;
    const std::size_t from = graph.index_of(edge.from), to = graph.index_of(edge.to);
    if (to == from + 1 && step[from] == nullptr) {
      step[from] = &edge;
    } else if (from == to + 1 && step[to] == nullptr) {
      step[to] = &edge;
      reversed[to] = true;
    }
  }
  for (std::size_t p = 0; p + 1 < n; ++p) {
    if (step[p] == nullptr) {
      stretch_[p + 1] = stretch_[p] + 1;  // poses_ and prefix_ restart at identity and zero
      continue;
    }
    stretch_[p + 1] = stretch_[p];
    const Edge& edge = *step[p];
    Eigen::Isometry3d Z = edge.T_from_to;
    Matrix6d covariance = edge_covariance(edge, graph.dimension());
    if (reversed[p]) {
      // (Z exp(xi))^-1 = Z^-1 exp(-Ad(Z) xi).
      const Matrix6d ad = adjoint(Z);
      covariance = ad * covariance * ad.transpose();
      Z = Z.inverse();
    }
    poses_[p + 1] = poses_[p] * Z;
    // P_{p+1} exp(xi) = exp(Ad(P_{p+1}) xi) P_{p+1}: a left perturbation carried by every later node.
    const Matrix6d ad = adjoint(poses_[p + 1]);
    Matrix6d part[3] = {Matrix6d::Zero(), Matrix6d::Zero(), covariance};
    part[0].topLeftCorner<3, 3>() = covariance.topLeftCorner<3, 3>();
    part[1].bottomRightCorner<3, 3>() = covariance.bottomRightCorner<3, 3>();
    part[2].topLeftCorner<3, 3>().setZero();
    part[2].bottomRightCorner<3, 3>().setZero();
    for (int k = 0; k < 3; ++k) prefix_[k][p + 1] = prefix_[k][p] + ad * part[k] * ad.transpose();
  }
}

Matrix6d OdometryChain::relative_covariance(std::size_t p, std::size_t q,
                                            const CovarianceScale& scale) const {
  // World-frame covariance of the steps between p and q; both P_p^-1 P_q and its inverse get, in q's
  // frame, Ad(P_q^-1) W Ad(P_q^-1)^T. Ad is linear, so the parts scale after the move.
  const std::size_t lo = std::min(p, q), hi = std::max(p, q);
  const double factor[3] = {scale.translation, scale.rotation, std::sqrt(scale.translation * scale.rotation)};
  Matrix6d world = Matrix6d::Zero();
  for (int k = 0; k < 3; ++k) world += factor[k] * (prefix_[k][hi] - prefix_[k][lo]);
  const Matrix6d ad = adjoint(poses_[q].inverse());
  return ad * world * ad.transpose();
}

}  // namespace topomap::posegraph
