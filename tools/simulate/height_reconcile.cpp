#include "tools/simulate/height_reconcile.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tools/simulate/trajectory.hpp"

namespace topomap::simulate {

namespace {

/// How fast a correction may drift along the path: 0.05 m standard deviation per sqrt(metre) driven (a
/// 3 m correction spread over 1 km costs a few units; one conflicting pair left costs thousands).
constexpr double kDriftPerSqrtMetre = 0.05;
/// Metres driven below which two poses count as this far apart (a car standing still may not jump).
constexpr double kMinStep_m = 0.1;
/// Standard deviation of a conflicting pair's height difference about its target, metres.
constexpr double kPairSigma_m = 0.02;
/// X-y offset (metres) at which a pair's weight is halved.
constexpr double kPairReach_m = 2.0;
/// Keeps the system definite (the corrections' common shift): 1 km standard deviation, metres.
constexpr double kPriorSigma_m = 1000.0;
constexpr int kMaxRounds = 12;

std::uint64_t pair_key(std::size_t i, std::size_t j) {
  return (std::uint64_t(i) << 32) | std::uint64_t(j);
}

}  // namespace

HeightReconciliation reconcile_heights(const io::Poses& T_world_lidar, const GroundPassOptions& options) {
  HeightReconciliation out;
  out.T_world_lidar = T_world_lidar;
  const std::size_t n = T_world_lidar.size();
  if (n < 2) return out;
  const std::vector<double> along = distance_along(T_world_lidar);
  std::vector<Eigen::Vector3d> original(n);
  for (std::size_t i = 0; i < n; ++i) original[i] = T_world_lidar[i].translation();
  const XyGrid grid(original, options.conflict_radius);  // x-y does not change
  const std::vector<Eigen::Vector2d> slope = road_slopes(original, along, options.max_grade);
  std::vector<double> correction(n, 0.0);
  // Pair (i < j) -> target z_j - z_i in metres: where pose j lies on the road of the earlier pose i (its
  // slope times their x-y offset), whether a revisit or the same stretch driven too steeply.
  std::unordered_map<std::uint64_t, double> targets;
  auto position = [&](std::size_t i) {
    return Eigen::Vector3d(original[i] + correction[i] * Eigen::Vector3d::UnitZ());
  };
  auto find_conflicts = [&]() {
    std::size_t found = 0;
    for (std::size_t j = 0; j < n; ++j)
      grid.for_each_near(original[j], [&](std::size_t i) {
        if (i >= j) return;
        const Eigen::Vector3d a = position(i), b = position(j);
        if (!heights_conflict(a, b, along[j] - along[i], slope[i], options)) return;
        ++found;
        targets.emplace(pair_key(i, j), slope[i].dot((b - a).head<2>()));
      });
    return found;
  };
  out.conflicts = find_conflicts();
  if (out.conflicts == 0) return out;
  for (int round = 0; round < kMaxRounds; ++round) {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    const auto add = [&](std::size_t r, std::size_t c, double v) {
      entries.emplace_back(static_cast<int>(r), static_cast<int>(c), v);
    };
    for (std::size_t i = 0; i < n; ++i) add(i, i, 1.0 / (kPriorSigma_m * kPriorSigma_m));
    for (std::size_t i = 1; i < n; ++i) {  // (c_i - c_{i-1})^2 w
      const double ds = std::max(kMinStep_m, along[i] - along[i - 1]);
      const double w = 1.0 / (kDriftPerSqrtMetre * kDriftPerSqrtMetre * ds);
      add(i, i, w), add(i - 1, i - 1, w), add(i, i - 1, -w), add(i - 1, i, -w);
    }
    for (const auto& [key, target] : targets) {  // (z_j + c_j - z_i - c_i - target)^2 wp
      const std::size_t i = key >> 32, j = key & 0xffffffffu;
      // A near pair's target is surer: the road continued from i over a longer offset misses its bends.
      const double reach = (original[j] - original[i]).head<2>().norm() / kPairReach_m;
      const double wp = 1.0 / (kPairSigma_m * kPairSigma_m * (1.0 + reach * reach));
      add(i, i, wp), add(j, j, wp), add(i, j, -wp), add(j, i, -wp);
      const double misfit = target - (original[j].z() - original[i].z());
      rhs[static_cast<Eigen::Index>(j)] += wp * misfit;
      rhs[static_cast<Eigen::Index>(i)] -= wp * misfit;
    }
    Eigen::SparseMatrix<double> normal(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    normal.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
    if (solver.info() != Eigen::Success)
      throw std::runtime_error("reconcile_heights: the system is singular");
    const Eigen::VectorXd c = solver.solve(rhs);
    for (std::size_t i = 0; i < n; ++i) correction[i] = c[static_cast<Eigen::Index>(i)];
    out.conflicts_left = find_conflicts();  // new conflicts join the system, old ones stay in it
    if (out.conflicts_left == 0) break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    out.T_world_lidar[i].translation().z() += correction[i];
    out.largest_correction_m = std::max(out.largest_correction_m, std::abs(correction[i]));
  }
  return out;
}

}  // namespace topomap::simulate
