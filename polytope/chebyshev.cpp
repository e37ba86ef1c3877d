#include "polytope/chebyshev.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>

namespace topomap::polytope {

namespace {

/// The dual LP's column j: plane j (j < m) or artificial j - m.
Eigen::Vector4d column(const Planes& planes, int j) {
  const int m = static_cast<int>(planes.size());
  if (j < m) return Eigen::Vector4d(planes[j].n.x(), planes[j].n.y(), planes[j].n.z(), 1.0);
  return Eigen::Vector4d::Unit(j - m);
}

class DualSimplex {
 public:
  explicit DualSimplex(const Planes& planes) : planes_(planes), m_(static_cast<int>(planes.size())) {
    for (int r = 0; r < 4; ++r) basis_[r] = m_ + r;
  }

  /// Runs one phase; returns false on the iteration limit.
  bool run(bool phase_one) {
    const Eigen::Vector4d rhs(0.0, 0.0, 0.0, 1.0);
    for (int iteration = 0; iteration < 50 * (m_ + 4); ++iteration) {
      Eigen::Matrix4d basis_matrix;
      for (int r = 0; r < 4; ++r) basis_matrix.col(r) = column(planes_, basis_[r]);
      binv_ = basis_matrix.inverse();
      Eigen::Vector4d cost_b;
      for (int r = 0; r < 4; ++r) cost_b[r] = cost(basis_[r], phase_one);
      pi_ = binv_.transpose() * cost_b;
      const bool bland = iteration > 4 * (m_ + 4);  // anti-cycling once progress stalls
      int entering = -1;
      double best = -1e-12;
      for (int j = 0; j < m_; ++j) {
        if (in_basis(j)) continue;
        const double reduced = cost(j, phase_one) - pi_.dot(column(planes_, j));
        if (reduced < best) {
          best = reduced;
          entering = j;
          if (bland) break;
        }
      }
      if (entering < 0) return true;
      const Eigen::Vector4d u = binv_ * column(planes_, entering);
      const Eigen::Vector4d x_b = binv_ * rhs;
      int leaving = -1;
      double ratio = std::numeric_limits<double>::infinity();
      for (int r = 0; r < 4; ++r) {
        if (u[r] <= 1e-12) continue;
        const double t = std::max(0.0, x_b[r]) / u[r];
        if (t < ratio - 1e-15 || (leaving >= 0 && t <= ratio + 1e-15 && basis_[r] < basis_[leaving])) {
          ratio = t;
          leaving = r;
        }
      }
      if (leaving < 0) return false;  // unbounded dual: the primal is infeasible
      basis_[leaving] = entering;
    }
    return false;
  }

  /// Artificial columns still basic after phase one (at level zero) are pivoted out.
  void drive_out_artificials() {
    for (int r = 0; r < 4; ++r) {
      if (basis_[r] < m_) continue;
      for (int j = 0; j < m_; ++j) {
        if (in_basis(j)) continue;
        Eigen::Matrix4d trial;
        for (int c = 0; c < 4; ++c) trial.col(c) = column(planes_, c == r ? j : basis_[c]);
        if (std::abs(trial.determinant()) > 1e-12) {
          basis_[r] = j;
          break;
        }
      }
    }
  }

  const Eigen::Vector4d& multipliers() const { return pi_; }

 private:
  double cost(int j, bool phase_one) const {
    if (phase_one) return j >= m_ ? 1.0 : 0.0;
    return j >= m_ ? 0.0 : planes_[j].offset;
  }
  bool in_basis(int j) const {
    for (int b : basis_)
      if (b == j) return true;
    return false;
  }

  const Planes& planes_;
  int m_;
  std::array<int, 4> basis_{};
  Eigen::Matrix4d binv_ = Eigen::Matrix4d::Identity();
  Eigen::Vector4d pi_ = Eigen::Vector4d::Zero();
};

}  // namespace

ChebyshevBall chebyshev_ball(const Planes& planes) {
  ChebyshevBall ball;
  if (planes.size() < 4) return ball;
  DualSimplex simplex(planes);
  if (!simplex.run(true)) return ball;
  simplex.drive_out_artificials();
  if (!simplex.run(false)) return ball;
  const Eigen::Vector4d& pi = simplex.multipliers();
  ball.centre = pi.head<3>();
  ball.radius = pi[3];
  for (const Plane& p : planes) ball.radius = std::min(ball.radius, p.offset - p.n.dot(ball.centre));
  ball.solved = std::isfinite(ball.radius);
  return ball;
}

}  // namespace topomap::polytope
