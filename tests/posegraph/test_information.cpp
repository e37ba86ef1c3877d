#include "posegraph/information.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <stdexcept>

namespace topomap::posegraph {
namespace {

/// A symmetric positive definite information matrix with strong off-diagonal terms.
Matrix6d correlated_information() {
  Matrix6d a;
  a << 2.0, 0.3, -0.5, 0.1, 0.0, 0.7,  //
      0.0, 1.5, 0.2, -0.4, 0.6, 0.0,   //
      0.0, 0.0, 3.0, 0.5, -0.2, 0.1,   //
      0.0, 0.0, 0.0, 1.0, 0.3, -0.6,   //
      0.0, 0.0, 0.0, 0.0, 2.5, 0.4,    //
      0.0, 0.0, 0.0, 0.0, 0.0, 1.2;
  return a.transpose() * a;
}

TEST(SqrtInformation, IsTheUpperCholeskyFactorAndWhitens) {
  const Matrix6d omega = correlated_information();
  const Matrix6d w = sqrt_information(omega);
  EXPECT_TRUE(w.isUpperTriangular(1e-12));
  EXPECT_TRUE((w.transpose() * w).isApprox(omega, 1e-12));
  const Eigen::Matrix<double, 6, 1> e =
      (Eigen::Matrix<double, 6, 1>() << 0.1, -0.2, 0.3, 0.05, -0.04, 0.02).finished();
  EXPECT_NEAR((w * e).squaredNorm(), e.dot(omega * e), 1e-12);
}

TEST(SqrtInformation, TheLowerFactorWouldBeWrongForThisMatrix) {
  // Guards the test above: for this Omega, weighting with L (not L^T) gives a different quadratic form.
  const Matrix6d omega = correlated_information();
  const Matrix6d lower = Eigen::LLT<Matrix6d>(omega).matrixL();
  EXPECT_FALSE((lower.transpose() * lower).isApprox(omega, 1e-3));
}

TEST(SqrtInformation, SingularSemiDefiniteStillWhitens) {
  Eigen::Matrix3d planar;
  planar << 4.0, 1.0, 0.5, 1.0, 3.0, -0.2, 0.5, -0.2, 2.0;
  const Matrix6d omega = embed_se2_information(planar);
  const Matrix6d w = sqrt_information(omega);
  EXPECT_TRUE((w.transpose() * w).isApprox(omega, 1e-12));
}

TEST(SqrtInformation, RejectsIndefiniteAndAsymmetric) {
  Eigen::Matrix3d indefinite = Eigen::Matrix3d::Identity();
  indefinite(2, 2) = -1.0;
  EXPECT_THROW(sqrt_information(indefinite), std::invalid_argument);
  Eigen::Matrix3d asymmetric = Eigen::Matrix3d::Identity();
  asymmetric(0, 1) = 0.5;
  EXPECT_THROW(sqrt_information(asymmetric), std::invalid_argument);
  EXPECT_FALSE(check_information(Eigen::Matrix3d::Zero()).empty());
  Eigen::Matrix3d with_nan = Eigen::Matrix3d::Identity();
  with_nan(1, 1) = std::nan("");
  EXPECT_FALSE(check_information(with_nan).empty());
  EXPECT_TRUE(check_information(Eigen::Matrix3d::Identity()).empty());
}

TEST(Se2Information, EmbedsAtXYYawAndBack) {
  Eigen::Matrix3d planar;
  planar << 4.0, 1.0, 0.5, 1.0, 3.0, -0.2, 0.5, -0.2, 2.0;
  const Matrix6d embedded = embed_se2_information(planar);
  EXPECT_EQ(embedded(0, 5), 0.5);
  EXPECT_EQ(embedded(5, 5), 2.0);
  EXPECT_EQ(embedded(2, 2), 0.0);
  EXPECT_EQ(se2_information(embedded), planar);
}

}  // namespace
}  // namespace topomap::posegraph
