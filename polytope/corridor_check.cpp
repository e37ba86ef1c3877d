// Checks of a corridor that do not trust how it was made: which parts of the path lie in no piece, and
// which cloud points lie strictly inside a piece.
#include <algorithm>
#include <utility>
#include <vector>

#include "polytope/corridor_piece.hpp"

namespace topomap::polytope {

namespace detail {

namespace {
/// A path point within this distance of a polytope counts as inside it, metres (as for "points inside").
constexpr double kInsideTolerance = 1e-9;
}  // namespace

std::pair<double, double> first_gap(const Polyline& path, const std::vector<CorridorPiece>& pieces) {
  std::vector<std::pair<double, double>> covered;
  for (std::size_t k = 0; k < path.segments(); ++k) {
    const double s0 = path.arc_at_waypoint(k), len = path.arc_at_waypoint(k + 1) - s0;
    covered.clear();
    for (const CorridorPiece& p : pieces) {
      double lo = 0.0, hi = 0.0;
      if (clip_segment(p.polytope.A, p.polytope.b, kInsideTolerance, path.waypoint(k), path.waypoint(k + 1),
                       0.0, lo, hi))
        covered.emplace_back(lo, hi);
    }
    std::sort(covered.begin(), covered.end());
    double reach = 0.0;  // [0, reach] of this segment is covered once one interval starts at 0
    bool started = false;
    for (const auto& [lo, hi] : covered) {
      if (lo > (started ? reach : 0.0)) return {s0 + (started ? reach : 0.0) * len, s0 + lo * len};
      started = true;
      reach = std::max(reach, hi);
    }
    if (!started) return {s0, s0 + len};
    if (reach < 1.0) return {s0 + reach * len, s0 + len};
  }
  return {1.0, 0.0};
}

}  // namespace detail

std::size_t points_strictly_inside(const Corridor& corridor, const std::vector<Eigen::Vector3d>& cloud,
                                   double tolerance) {
  std::size_t inside = 0;
  for (const CorridorPiece& piece : corridor.pieces) {
    const Polytope& p = piece.polytope;
    for (const Eigen::Vector3d& x : cloud) {
      if (!x.allFinite()) continue;
      bool strictly = true;
      for (Eigen::Index i = 0; i < p.A.rows() && strictly; ++i)
        strictly = p.A.row(i).dot(x) - p.b[i] < -tolerance;
      inside += strictly ? 1 : 0;
    }
  }
  return inside;
}

}  // namespace topomap::polytope
