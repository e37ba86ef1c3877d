#include "polytope/deepest_point.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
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
/// How far the optimal vertex may lie beyond a row, metres per metre of the row's offset (in the shifted
/// problem): rounding of a well-conditioned vertex is ~1e-15 of that.
constexpr double kFeasibleSlack_m = 1e-9;
/// How far Harris' ratio test lets a move overshoot a row to choose a steeper one, metres.
constexpr double kHarrisSlack_m = 1e-10;
/// Rows whose normals and offsets differ by at most this (unit normals; metres, per metre of offset) are
/// one row: a cloud moved 1e6 m away gives planes that differ by its rounding (1e-10), and two of them
/// in one basis make it singular to the millimetre.
constexpr double kNearCopy = 1e-9;

/// A move of s-level within the null space of projector P: its longest column among the x, y, z axes (the
/// lowest axis of equal length, within kTieLength), turned upwards in s, or when level in s, so that its
/// first clear component is positive. Ties decided by rule, not by rounding, so that the point found on a
/// flat optimum (a slab's width binds and the rest is free) does not depend on the projector's last bits.
Eigen::Vector4d level_move(const Eigen::Matrix4d& P) {
  constexpr double kTieLength = 1e-9, kLevel = 1e-12;
  const Eigen::Vector3d length = P.topLeftCorner<4, 3>().colwise().norm().transpose();
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (length(k) > length(axis) + kTieLength) axis = k;
  Eigen::Vector4d d = P.col(axis);
  if (d(3) < -kLevel) return -d;
  if (d(3) > kLevel) return d;
  for (int k = 0; k < 3; ++k)
    if (std::abs(d(k)) > kTieLength) return d(k) < 0.0 ? Eigen::Vector4d(-d) : d;
  return d;
}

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
  const auto candidate = [&](std::size_t j, double& rate) {
    rate = rows_[j].dot(d);
    return rate > kTolerance && !in_basis(basis, m, static_cast<int>(j)) &&
           !copies_basis_row(rows_, rhs_, basis, m, j);
  };
  if (!harris_) {
    for (std::size_t j = 0; j < rows_.size(); ++j) {
      double rate = 0.0;
      if (!candidate(j, rate)) continue;
      const double step = std::max(0.0, rhs_[j] - rows_[j].dot(z)) / rate;
      if (step < t) {  // strict: ties keep the smallest index (Bland)
        t = step;
        best = static_cast<int>(j);
      }
    }
    return best;
  }
  // Harris' two passes: the longest step that overshoots no row by more than kHarrisSlack_m, then among the
  // rows that block within it the one the move meets most steeply (a row nearly parallel to the move makes a
  // nearly singular basis), the lowest index on ties.
  double reach = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    double rate = 0.0;
    if (candidate(j, rate))
      reach = std::min(reach, (std::max(0.0, rhs_[j] - rows_[j].dot(z)) + kHarrisSlack_m) / rate);
  }
  double steepest = 0.0;
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    double rate = 0.0;
    if (!candidate(j, rate)) continue;
    const double step = std::max(0.0, rhs_[j] - rows_[j].dot(z)) / rate;
    if (step <= reach && rate > steepest) {
      steepest = rate;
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
    // Move within the tight rows' null space, never downwards in s: the region is bounded that way. The
    // projector comes from an orthonormal basis of the rows (Householder QR): I - G^T (G G^T)^-1 G through
    // an explicit inverse is wrong by O(1) when two tight rows are nearly parallel (planes 2e-4 rad apart:
    // it moved the point off the null space, and the vertex the basis then defined lay 11 m outside the box).
    Eigen::Matrix<double, 4, Eigen::Dynamic> Gt(4, m);
    for (int r = 0; r < m; ++r) Gt.col(r) = rows_[static_cast<std::size_t>(basis[r])];
    const Eigen::Matrix4d Q =
        Eigen::HouseholderQR<Eigen::Matrix<double, 4, Eigen::Dynamic>>(Gt).householderQ();
    const Eigen::Matrix4d P = Q.rightCols(4 - m) * Q.rightCols(4 - m).transpose();
    Eigen::Vector4d d = P * kObjective;
    if (d.norm() < kNullProjection) d = level_move(P);
    d.normalize();
    double t = 0.0;
    const int hit = ratio_test(z, d, basis, m, t);
    if (hit < 0) return false;
    z += t * d;
    basis[m] = hit;
  }
  return true;
}

void DeepestPointLp::drop_near_copies() {
  // Sorted on the normal's x, a row's near copies follow it within kNearCopy; of each group the lowest
  // offset stays (the region grows by at most kNearCopy metres), the others leave.
  order_.resize(rows_.size());
  for (std::size_t k = 0; k < rows_.size(); ++k) order_[k] = k;
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return rows_[a](0) < rows_[b](0) || (rows_[a](0) == rows_[b](0) && a < b);
  });
  keep_.assign(rows_.size(), 1);
  for (std::size_t x = 0; x < order_.size(); ++x) {
    const std::size_t i = order_[x];
    if (!keep_[i]) continue;
    for (std::size_t y = x + 1; y < order_.size() && rows_[order_[y]](0) - rows_[i](0) <= kNearCopy; ++y) {
      const std::size_t j = order_[y];
      if (!keep_[j] || (rows_[j] - rows_[i]).lpNorm<Eigen::Infinity>() > kNearCopy ||
          std::abs(rhs_[j] - rhs_[i]) > kNearCopy * (1.0 + std::abs(rhs_[i])))
        continue;
      const std::size_t looser = rhs_[j] < rhs_[i] || (rhs_[j] == rhs_[i] && j < i) ? i : j;
      keep_[looser] = 0;
      if (looser == i) break;  // j took i's place; its own copies are met when j's turn comes
    }
  }
  std::size_t n = 0;
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    if (!keep_[k]) continue;
    rows_[n] = rows_[k];
    rhs_[n++] = rhs_[k];
  }
  rows_.resize(n);
  rhs_.resize(n);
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
