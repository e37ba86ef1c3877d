#include "posegraph/information.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

namespace topomap::posegraph {

namespace {

constexpr int kSe2Axes[3] = {0, 1, 5};

template <int N>
Eigen::Matrix<double, N, N> upper_factor(const Eigen::Matrix<double, N, N>& information) {
  const std::string problem = check_information(information);
  if (!problem.empty()) throw std::invalid_argument("information matrix: " + problem);
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(information);
  if (llt.info() == Eigen::Success) return llt.matrixU();
  // Singular: W = D^1/2 V^T also satisfies W^T W = Omega.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(information);
  const Eigen::Matrix<double, N, 1> root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return root.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

Matrix6d sqrt_information(const Matrix6d& information) {
  return upper_factor<6>(information);
}

Eigen::Matrix3d sqrt_information(const Eigen::Matrix3d& information) {
  return upper_factor<3>(information);
}

std::string check_information(const Eigen::MatrixXd& information) {
  if (information.rows() != information.cols()) return "not square";
  if (!information.allFinite()) return "has a non-finite entry";
  const double size = information.cwiseAbs().maxCoeff();
  if (size == 0.0) return "is zero";
  const double asymmetry = (information - information.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * size) return "is not symmetric";
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(information, Eigen::EigenvaluesOnly);
  if (eig.eigenvalues().minCoeff() < -1e-9 * size) return "is not positive semi-definite";
  return {};
}

Matrix6d embed_se2_information(const Eigen::Matrix3d& information_xy_yaw) {
  Matrix6d embedded = Matrix6d::Zero();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) embedded(kSe2Axes[r], kSe2Axes[c]) = information_xy_yaw(r, c);
  }
  return embedded;
}

Eigen::Matrix3d se2_information(const Matrix6d& information) {
  Eigen::Matrix3d block;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) block(r, c) = information(kSe2Axes[r], kSe2Axes[c]);
  }
  return block;
}

}  // namespace topomap::posegraph
