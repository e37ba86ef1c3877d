// The simplex's moves for DeepestPointLp: the crash from the top of the region to a first vertex, the
// ratio test (Bland's or Harris'), and the merge of rows that are copies to rounding.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "polytope/deepest_point.hpp"

namespace topomap::polytope {

namespace {
/// A projected objective shorter than this (dimensionless, the objective is a unit vector) has no
/// direction of its own: the move follows the null space's longest axis instead.
constexpr double kNullProjection = 1e-9;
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
    Eigen::Vector4d d = P.col(3);  // the objective, maximise s, projected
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

}  // namespace topomap::polytope
