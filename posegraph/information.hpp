#pragma once
/// \file
/// Information matrices: checking them, their square root for whitening, and the SE(2) embedding.

#include <Eigen/Core>
#include <string>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

/// The whitening factor W with W^T W = Omega, so that e^T Omega e = |W e|^2.
/// With the Cholesky factorisation Omega = L L^T (L lower), W = L^T, the UPPER factor: L itself would
/// give e^T L^T L e, which differs from e^T Omega e whenever Omega is not diagonal.
/// A singular positive semi-definite Omega (e.g. an SE(2) block inside a 6x6) falls back to
/// W = D^1/2 V^T from Omega = V D V^T. Throws std::invalid_argument when Omega is not symmetric
/// positive semi-definite.
Matrix6d sqrt_information(const Matrix6d& information);
Eigen::Matrix3d sqrt_information(const Eigen::Matrix3d& information);

/// Empty when Omega is finite, symmetric (relative 1e-9) and positive semi-definite (relative 1e-9);
/// otherwise a sentence saying what is wrong.
std::string check_information(const Eigen::MatrixXd& information);

/// The 6x6 information of an SE(2) edge: the 3x3 over (x, y, yaw) placed at rows/columns 0, 1, 5.
Matrix6d embed_se2_information(const Eigen::Matrix3d& information_xy_yaw);
/// The inverse of embed_se2_information(): rows/columns 0, 1, 5.
Eigen::Matrix3d se2_information(const Matrix6d& information);

}  // namespace topomap::posegraph
