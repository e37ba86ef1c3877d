#include "polytope/deepest_point.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace topomap::polytope {

namespace {
constexpr double kTolerance = 1e-12;  ///< on multipliers and on unit-length directions
/// A projected objective shorter than this (dimensionless, the objective is a unit vector) has no
/// direction of its own: the move follows the null space's longest axis instead.
constexpr double kNullProjection = 1e-9;
const Eigen::Vector4d kObjective(0.0, 0.0, 0.0, 1.0);  ///< maximise s

bool in_basis(const int* basis, int m, int k) {
  return std::find(basis, basis + m, k) != basis + m;
}

/// Row k equals a row of the basis (two facets of one face give two equal planes). Its rate along a move
/// that keeps the basis rows tight is zero but for rounding, and rounding can pass kTolerance (1.2e-12
/// seen): entering, it would make the basis singular.
bool copies_basis_row(const std::vector<Eigen::Vector4d>& rows, const std::vector<double>& rhs,
                      const int* basis, int m, std::size_t k) {
  for (int r = 0; r < m; ++r) {
    const auto b = static_cast<std::size_t>(basis[r]);
    if (rows[b] == rows[k] && rhs[b] == rhs[k]) return true;
  }
  return false;
}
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

int DeepestPointLp::ratio_test(const Eigen::Vector4d& z, const Eigen::Vector4d& d, const int* basis, int m,
                               double& t) const {
  int best = -1;
  t = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const double rate = rows_[j].dot(d);
    if (rate <= kTolerance || in_basis(basis, m, static_cast<int>(j))) continue;
    if (copies_basis_row(rows_, rhs_, basis, m, j)) continue;
    const double step = std::max(0.0, rhs_[j] - rows_[j].dot(z)) / rate;
    if (step < t) {  // strict: ties keep the smallest index (Bland)
      t = step;
      best = static_cast<int>(j);
    }
  }
  return best;
}

bool DeepestPointLp::crash(Eigen::Vector4d& z, int basis[4]) {
  // Start at x = x_ref (the origin of the shifted problem) on the top of the region: s = min slack.
  const auto lowest = std::min_element(rhs_.begin(), rhs_.end());
  z = Eigen::Vector4d(0.0, 0.0, 0.0, *lowest);
  basis[0] = static_cast<int>(lowest - rhs_.begin());
  for (int m = 1; m < 4; ++m) {
    // Move within the tight rows' null space, never downwards in s: the region is bounded that way.
    Eigen::MatrixXd G(m, 4);
    for (int r = 0; r < m; ++r) G.row(r) = rows_[static_cast<std::size_t>(basis[r])].transpose();
    const Eigen::Matrix4d P = Eigen::Matrix4d::Identity() - G.transpose() * (G * G.transpose()).inverse() * G;
    Eigen::Vector4d d = P * kObjective;
    if (d.norm() < kNullProjection) {
      Eigen::Index axis = 0;
      P.topLeftCorner<4, 3>().colwise().norm().maxCoeff(&axis);
      d = P.col(axis);
      if (d(3) < 0.0) d = -d;
    }
    d.normalize();
    double t = 0.0;
    const int hit = ratio_test(z, d, basis, m, t);
    if (hit < 0) return false;
    z += t * d;
    basis[m] = hit;
  }
  return true;
}

DeepestPoint DeepestPointLp::run() {
  DeepestPoint result;
  if (rows_.size() < 4) return result;
  // Shift to a nearby origin so that slacks are metres, not kilometres: the mean of the planes' feet.
  Eigen::Vector3d x_ref = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < rows_.size(); ++k) x_ref += rows_[k].head<3>() * rhs_[k];
  x_ref /= static_cast<double>(rows_.size());
  for (std::size_t k = 0; k < rows_.size(); ++k) rhs_[k] -= rows_[k].head<3>().dot(x_ref);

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
    if (leave < 0) {  // c = B^T multipliers with multipliers >= 0: optimal (KKT)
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
