#include "polytope/deepest_point.hpp"

#include <Eigen/LU>
#include <cmath>

namespace topomap::polytope {

namespace {
const Eigen::Vector4d kObjective(0.0, 0.0, 0.0, 1.0);  ///< maximise s
/// How far the optimal vertex may lie beyond a row, metres per metre of the row's offset (in the shifted
/// problem): rounding of a well-conditioned vertex is ~1e-15 of that.
constexpr double kFeasibleSlack_m = 1e-9;
}  // namespace

DeepestPoint DeepestPointLp::solve(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b) {
  rows_.clear();
  rhs_.clear();
  append(A, b);
  return run();
}

DeepestPoint DeepestPointLp::solve(const Eigen::MatrixX3d& A1, const Eigen::VectorXd& b1,
                                   const Eigen::MatrixX3d& A2, const Eigen::VectorXd& b2) {
  rows_.clear();
  rhs_.clear();
  append(A1, b1);
  append(A2, b2);
  return run();
}

DeepestPoint DeepestPointLp::solve(const Planes& planes) {
  rows_.clear();
  rhs_.clear();
  for (const Plane& p : planes) {
    rows_.emplace_back(p.n.x(), p.n.y(), p.n.z(), 1.0);
    rhs_.push_back(p.offset);
  }
  return run();
}

void DeepestPointLp::append(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b) {
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    rows_.emplace_back(A(k, 0), A(k, 1), A(k, 2), 1.0);
    rhs_.push_back(b(k));
  }
}

bool DeepestPointLp::feasible(const Eigen::Vector4d& z) const {
  for (std::size_t j = 0; j < rows_.size(); ++j)
    if (rows_[j].dot(z) - rhs_[j] > kFeasibleSlack_m * (1.0 + std::abs(rhs_[j]))) return false;
  return true;
}

DeepestPoint DeepestPointLp::run() {
  if (rows_.size() < 4) return DeepestPoint{};
  // Shift to a nearby origin so that slacks are metres, not kilometres: the mean of the planes' feet.
  Eigen::Vector3d x_ref = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < rows_.size(); ++k) x_ref += rows_[k].head<3>() * rhs_[k];
  x_ref /= static_cast<double>(rows_.size());
  for (std::size_t k = 0; k < rows_.size(); ++k) rhs_[k] -= rows_[k].head<3>().dot(x_ref);
  // Bland's rule first. When its vertex fails the check (a nearly singular basis on the way), near copies
  // of rows are merged and it runs again; then Harris' ratio test, which avoids rows nearly parallel to
  // the move.
  harris_ = false;
  DeepestPoint result = run_once(x_ref);
  if (result.solved) return result;
  const std::size_t before = rows_.size();
  drop_near_copies();
  if (rows_.size() < 4) return result;
  if (rows_.size() < before) result = run_once(x_ref);
  if (result.solved) return result;
  harris_ = true;
  result = run_once(x_ref);
  harris_ = false;
  return result;
}

DeepestPoint DeepestPointLp::run_once(const Eigen::Vector3d& x_ref) {
  DeepestPoint result;
  Eigen::Vector4d z;
  int basis[4];
  if (!crash(z, basis)) return result;
  const std::size_t max_iterations = 50 * rows_.size() + 100;
  for (std::size_t iteration = 0; iteration < max_iterations; ++iteration) {
    Eigen::Matrix4d B;
    Eigen::Vector4d h;
    for (int r = 0; r < 4; ++r) {
      B.row(r) = rows_[static_cast<std::size_t>(basis[r])].transpose();
      h(r) = rhs_[static_cast<std::size_t>(basis[r])];
    }
    const Eigen::Matrix4d B_inverse = B.inverse();
    z = B_inverse * h;  // the vertex, recomputed from its rows to keep round-off from accumulating
    const Eigen::Vector4d multipliers = B_inverse.transpose() * kObjective;
    int leave = -1;
    for (int r = 0; r < 4; ++r) {
      if (multipliers(r) < -kTolerance && (leave < 0 || basis[r] < basis[leave])) leave = r;
    }
    if (!z.allFinite() || !multipliers.allFinite()) return result;  // a singular basis: not solved
    if (leave < 0) {                    // c = B^T multipliers with multipliers >= 0: optimal (KKT)
      if (!feasible(z)) return result;  // a vertex of an ill-conditioned basis: not a result
      result.solved = true;
      result.depth = z(3);
      result.point = x_ref + z.head<3>();
      return result;
    }
    const Eigen::Vector4d d = (-B_inverse.col(leave)).normalized();  // leaves row `leave`, keeps the others
    double t = 0.0;
    const int enter = ratio_test(z, d, basis, 4, t);
    if (enter < 0) return result;
    basis[leave] = enter;
  }
  return result;
}

}  // namespace topomap::polytope
