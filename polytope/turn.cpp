#include "polytope/turn.hpp"

#include "polytope/clip_volume.hpp"
#include "polytope/covers.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>

namespace topomap::polytope {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Wolfe's stopping rule, relative to the points' squared size: no point improves |x|^2 by more.
constexpr double kWolfeRelativeGap = 1e-12;
/// Affine weights at or below this are taken as zero (the point leaves the corral).
constexpr double kWolfeWeightZero = 1e-12;
constexpr int kWolfeMaxIterations = 64;
/// A turn whose normal differs by less than this (unit-vector components) is no turn.
constexpr double kSameNormal = 1e-9;
/// A turn is kept when it grows the polytope by more than this fraction of its volume: smaller gains are
/// the intersections' rounding, and the same cloud 1e6 m away must give the same polytope.
constexpr double kMinTurnGain = 1e-9;

/// The affine combination of `corral` (weights summing to one) nearest the origin, in `weights`.
void affine_minimum(const std::vector<Eigen::Vector3d>& corral, Eigen::VectorXd& weights) {
  const auto k = static_cast<Eigen::Index>(corral.size());
  weights.setZero(k);
  if (k == 1) {
    weights[0] = 1.0;
    return;
  }
  // x = s0 + D beta, beta the least-squares solution of D beta = -s0 (rank-deficient corrals included).
  Eigen::MatrixXd d(3, k - 1);
  for (Eigen::Index j = 1; j < k; ++j) d.col(j - 1) = corral[j] - corral[0];
  const Eigen::VectorXd beta = d.completeOrthogonalDecomposition().solve(-corral[0]);
  weights[0] = 1.0 - beta.sum();
  weights.tail(k - 1) = beta;
}

}  // namespace

Eigen::Vector3d nearest_point_of_hull(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return Eigen::Vector3d::Zero();
  double scale = 0.0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    scale = std::max(scale, points[i].squaredNorm());
    if (points[i].squaredNorm() < points[first].squaredNorm()) first = i;
  }
  std::vector<Eigen::Vector3d> corral{points[first]};
  Eigen::VectorXd weights = Eigen::VectorXd::Ones(1), affine;
  Eigen::Vector3d x = points[first];
  for (int iteration = 0; iteration < kWolfeMaxIterations; ++iteration) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
      if (points[i].dot(x) < points[best].dot(x)) best = i;
    if (x.squaredNorm() - points[best].dot(x) <= kWolfeRelativeGap * scale) break;
    corral.push_back(points[best]);
    weights.conservativeResize(static_cast<Eigen::Index>(corral.size()));
    weights[weights.size() - 1] = 0.0;
    for (;;) {  // the minor cycle: move towards the corral's affine minimum until it is in its hull
      affine_minimum(corral, affine);
      if ((affine.array() > kWolfeWeightZero).all()) {
        weights = affine;
        break;
      }
      double theta = 1.0;
      for (Eigen::Index j = 0; j < affine.size(); ++j)
        if (affine[j] <= kWolfeWeightZero && weights[j] - affine[j] > 0.0)
          theta = std::min(theta, weights[j] / (weights[j] - affine[j]));
      weights = theta * affine + (1.0 - theta) * weights;
      std::vector<Eigen::Vector3d> kept;
      std::vector<double> kept_weights;
      for (Eigen::Index j = 0; j < weights.size(); ++j)
        if (weights[j] > kWolfeWeightZero) kept.push_back(corral[j]), kept_weights.push_back(weights[j]);
      if (kept.empty()) kept.push_back(corral.back()), kept_weights.push_back(1.0);
      corral = std::move(kept);
      weights =
          Eigen::Map<Eigen::VectorXd>(kept_weights.data(), static_cast<Eigen::Index>(kept_weights.size()));
      weights /= weights.sum();
      if (corral.size() == 1) break;
    }
    x.setZero();
    for (std::size_t j = 0; j < corral.size(); ++j) x += weights[static_cast<Eigen::Index>(j)] * corral[j];
  }
  return x;
}

int turn_planes(Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
                const std::vector<PointRef>& refs, const std::vector<int>& subset, double tolerance,
                double min_offset) {
  const std::size_t m = planes.size(), count = subset.size();
  auto point = [&](std::size_t k) -> const Eigen::Vector3d& {
    return points_local[static_cast<std::size_t>(subset[k])];
  };
  auto keeps_out = [&](const Plane& p, const Eigen::Vector3d& x) {
    return polytope::keeps_out(p, x, tolerance);
  };
  // How many planes keep each point out; the points with one are those a plane alone keeps out.
  thread_local std::vector<std::uint16_t> covers;
  if (!count_covers(planes, points_local, subset, tolerance, covers))
    return 0;  // a point inside: not a point-free polytope, nothing is turned
  thread_local std::vector<int> order;
  order.resize(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return planes[a].offset < planes[b].offset; });
  thread_local PlaneSwapVolume volumes;
  if (!volumes.assign(planes)) return 0;  // a box face missing: nothing bounds what turns
  double volume = volumes.volume_m3();    // m^3, what the gains are compared with
  thread_local std::vector<Eigen::Vector3d> alone;
  thread_local std::vector<std::size_t> alone_k;
  int turned = 0;
  for (int j : order) {
    Plane& p = planes[static_cast<std::size_t>(j)];
    if (p.source.kind == PlaneSource::Kind::box) continue;
    alone.clear(), alone_k.clear();
    for (std::size_t k = 0; k < count; ++k)
      if (covers[k] == 1 && keeps_out(p, point(k))) alone.push_back(point(k)), alone_k.push_back(k);
    Plane next = p;
    if (alone.empty()) {
      next.offset = kInfinity;
    } else {
      const Eigen::Vector3d nearest = nearest_point_of_hull(alone);
      if (!(nearest.norm() > min_offset)) continue;
      next.n = nearest.normalized();
      std::size_t binding = 0;
      for (std::size_t i = 1; i < alone.size(); ++i)
        if (next.n.dot(alone[i]) < next.n.dot(alone[binding])) binding = i;
      next.offset = next.n.dot(alone[binding]);
      if (!(next.offset > p.offset + tolerance) || !(next.offset > min_offset) ||
          (next.n - p.n).cwiseAbs().maxCoeff() < kSameNormal)
        continue;
      next.source.kind = PlaneSource::Kind::fixed;
      next.source.fixed_normal = next.n;
      next.source.offset_ref = refs[static_cast<std::size_t>(subset[alone_k[binding]])];
      next.source.offset_at_margin = false;
      const double gain = volumes.gain_m3(static_cast<std::size_t>(j), next, kMinTurnGain * volume);
      if (!(gain > kMinTurnGain * volume)) continue;
      volume += gain;
    }
    recount_covers(p, &next, 1, points_local, subset, tolerance, covers);
    p = next;
    ++turned;
    volumes.replace(static_cast<std::size_t>(j), next);
  }
  erase_dropped(planes);
  return turned;
}

}  // namespace topomap::polytope
