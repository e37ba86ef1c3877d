#include "posegraph/residuals.hpp"

#include <ceres/autodiff_cost_function.h>
#include <ceres/loss_function.h>

#include <Eigen/Geometry>
#include <cmath>

#include "posegraph/information.hpp"
#include "posegraph/se2.hpp"

namespace topomap::posegraph::internal {

namespace {

/// g2o's EdgeSE3 error, e = [t(delta); vec(q(delta))], delta = Z^-1 (X_i^-1 X_j), whitened.
class Se3Residual {
 public:
  explicit Se3Residual(const Edge& edge)
      : q_to_from_measured_(Eigen::Quaterniond(edge.T_from_to.linear()).normalized().conjugate()),
        p_from_to_measured_(edge.T_from_to.translation()),
        sqrt_information_(sqrt_information(edge.information)) {}

  template <typename T>
  bool operator()(const T* p_world_i, const T* q_world_i, const T* p_world_j, const T* q_world_j,
                  T* residual) const {
    using Vector3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Vector3> p_i(p_world_i), p_j(p_world_j);
    const Eigen::Map<const Eigen::Quaternion<T>> q_i(q_world_i), q_j(q_world_j);
    const Eigen::Quaternion<T> q_i_world = q_i.conjugate();
    const Eigen::Quaternion<T> q_z_inverse = q_to_from_measured_.template cast<T>();
    const Vector3 p_i_j = q_i_world * (p_j - p_i);
    const Eigen::Quaternion<T> q_delta = q_z_inverse * (q_i_world * q_j);
    Eigen::Matrix<T, 6, 1> error;
    error.template head<3>() = q_z_inverse * (p_i_j - p_from_to_measured_.template cast<T>());
    // q and -q are the same rotation; g2o takes the one with w >= 0 so that vec(q) is the small one.
    error.template tail<3>() = q_delta.w() < T(0) ? Vector3(-q_delta.vec()) : Vector3(q_delta.vec());
    Eigen::Map<Eigen::Matrix<T, 6, 1>> whitened(residual);
    whitened = sqrt_information_.template cast<T>() * error;
    return true;
  }

 private:
  Eigen::Quaterniond q_to_from_measured_;
  Eigen::Vector3d p_from_to_measured_;
  Matrix6d sqrt_information_;
};

/// g2o's EdgeSE2 error [R_z^T (R_i^T (t_j - t_i) - t_z); wrap(yaw_j - yaw_i - yaw_z)], whitened.
class Se2Residual {
 public:
  explicit Se2Residual(const Edge& edge)
      : xy_measured_(edge.T_from_to.translation().head<2>()),
        yaw_measured_(yaw_of(edge.T_from_to)),
        sqrt_information_(sqrt_information(se2_information(edge.information))) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* pose_j, T* residual) const {
    using Vector2 = Eigen::Matrix<T, 2, 1>;
    const Vector2 xy_i_j = rotation(-pose_i[2]) * Vector2(pose_j[0] - pose_i[0], pose_j[1] - pose_i[1]);
    Eigen::Matrix<T, 3, 1> error;
    error.template head<2>() = rotation(T(-yaw_measured_)) * (xy_i_j - xy_measured_.template cast<T>());
    error(2) = wrap(pose_j[2] - pose_i[2] - T(yaw_measured_));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> whitened(residual);
    whitened = sqrt_information_.template cast<T>() * error;
    return true;
  }

 private:
  template <typename T>
  static Eigen::Matrix<T, 2, 2> rotation(const T& yaw) {
    using std::cos;
    using std::sin;
    Eigen::Matrix<T, 2, 2> r;
    r << cos(yaw), -sin(yaw), sin(yaw), cos(yaw);
    return r;
  }

  /// Wraps to [-pi, pi); floor has a zero derivative, so the Jacobian is that of the angle itself.
  template <typename T>
  static T wrap(const T& angle) {
    using std::floor;
    const T two_pi = T(2.0 * M_PI);
    return angle - two_pi * floor((angle + T(M_PI)) / two_pi);
  }

  Eigen::Vector2d xy_measured_;
  double yaw_measured_;
  Eigen::Matrix3d sqrt_information_;
};

}  // namespace

ceres::CostFunction* make_se3_cost(const Edge& edge) {
  return new ceres::AutoDiffCostFunction<Se3Residual, 6, 3, 4, 3, 4>(new Se3Residual(edge));
}

ceres::CostFunction* make_se2_cost(const Edge& edge) {
  return new ceres::AutoDiffCostFunction<Se2Residual, 3, 3, 3>(new Se2Residual(edge));
}

ceres::LossFunction* make_loss(const RobustLoss& loss) {
  switch (loss.type) {
    case RobustLoss::Type::kHuber:
      return new ceres::HuberLoss(loss.scale);
    case RobustLoss::Type::kCauchy:
      return new ceres::CauchyLoss(loss.scale);
    case RobustLoss::Type::kNone:
      break;
  }
  return nullptr;
}

}  // namespace topomap::posegraph::internal
