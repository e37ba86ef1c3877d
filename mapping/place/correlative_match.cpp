#include "mapping/place/correlative_match.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace topomap::mapping {

namespace {

/// Occupied cells of a cloud's height band, as cell centres in the cloud's frame (x, y), deduplicated.
std::vector<Eigen::Vector2d> occupied_cells(const std::vector<Eigen::Vector3d>& points, double cell,
                                            const CorrelativeOptions& o) {
  std::set<std::pair<int, int>> seen;
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : points) {
    if (p.z() < o.min_height || p.z() > o.max_height) continue;
    const int ix = static_cast<int>(std::floor(p.x() / cell)),
              iy = static_cast<int>(std::floor(p.y() / cell));
    if (seen.emplace(ix, iy).second) out.emplace_back((ix + 0.5) * cell, (iy + 0.5) * cell);
  }
  return out;
}

/// A dense occupancy raster of the target: 2 on a target cell, 1 next to one, so that a source cell that
/// falls beside a target cell (both clouds are discretised) still counts, but less than an exact hit,
/// which keeps the best alignment unique instead of a plateau one cell wide.
class HitGrid {
 public:
  HitGrid(const std::vector<Eigen::Vector2d>& cells, double cell, double margin) : cell_(cell) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (const auto& c : cells) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
    origin_ = lo - Eigen::Vector2d::Constant(margin);
    nx_ = static_cast<int>((hi.x() - lo.x() + 2 * margin) / cell) + 2;
    ny_ = static_cast<int>((hi.y() - lo.y() + 2 * margin) / cell) + 2;
    hit_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
    for (const auto& c : cells) {
      const int ix = index_x(c.x()), iy = index_y(c.y());
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) set(ix + dx, iy + dy, dx == 0 && dy == 0 ? 2 : 1);
    }
  }
  /// 0, 1 or 2 (see the class comment).
  int hit(const Eigen::Vector2d& p) const {
    const int ix = index_x(p.x()), iy = index_y(p.y());
    if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return 0;
    return hit_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix)];
  }

 private:
  int index_x(double x) const { return static_cast<int>(std::floor((x - origin_.x()) / cell_)); }
  int index_y(double y) const { return static_cast<int>(std::floor((y - origin_.y()) / cell_)); }
  void set(int ix, int iy, char weight) {
    if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return;
    char& h =
        hit_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix)];
    h = std::max(h, weight);
  }
  double cell_;
  Eigen::Vector2d origin_;
  int nx_ = 0, ny_ = 0;
  std::vector<char> hit_;
};

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
  double score = -1;
};

/// Exhaustive search on a lattice: yaw steps of about one cell at 20 m range, translation steps of a cell.
Pose2 search(const std::vector<Eigen::Vector2d>& source, const HitGrid& grid, const Pose2& centre,
             double half_xy, double half_yaw, double cell) {
  Pose2 best;
  const double yaw_step = std::max(cell / 20.0, 1e-3);
  const int n_yaw = static_cast<int>(std::ceil(half_yaw / yaw_step));
  const int n_xy = static_cast<int>(std::ceil(half_xy / cell));
  std::vector<Eigen::Vector2d> rotated(source.size());
  for (int k = -n_yaw; k <= n_yaw; ++k) {
    const double yaw = centre.yaw + k * yaw_step;
    const Eigen::Rotation2Dd R(yaw);
    for (std::size_t i = 0; i < source.size(); ++i) rotated[i] = R * source[i];
    for (int ix = -n_xy; ix <= n_xy; ++ix)
      for (int iy = -n_xy; iy <= n_xy; ++iy) {
        const Eigen::Vector2d t(centre.x + ix * cell, centre.y + iy * cell);
        int hits = 0;
        for (const auto& p : rotated) hits += grid.hit(p + t);
        const double score =
            0.5 * static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(source.size(), 1));
        if (score > best.score) best = {t.x(), t.y(), yaw, score};
      }
  }
  return best;
}

}  // namespace

CorrelativeResult correlative_match(const std::vector<Eigen::Vector3d>& source,
                                    const std::vector<Eigen::Vector3d>& target,
                                    const Eigen::Isometry3d& guess, const CorrelativeOptions& options) {
  CorrelativeResult result;
  result.T_target_source = guess;
  // Heading of the guess, and the tilt that remains once it is taken out (R = Rz(yaw) * tilt).
  const Eigen::Matrix3d& R = guess.linear();
  const double yaw0 = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d R_tilt = Eigen::AngleAxisd(-yaw0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  const Pose2 start{guess.translation().x(), guess.translation().y(), yaw0, 0.0};
  Pose2 best = start;
  for (const double cell : {4.0 * options.resolution, options.resolution}) {
    const auto src = occupied_cells(source, cell, options);
    const auto tgt = occupied_cells(target, cell, options);
    if (src.empty() || tgt.empty()) return result;
    const HitGrid grid(tgt, cell, options.search_xy + 100.0);
    const bool coarse = cell > options.resolution;
    best = search(src, grid, coarse ? start : best, coarse ? options.search_xy : 2.0 * cell * 4.0,
                  coarse ? options.search_yaw : 4.0 * cell / 20.0, cell);
    result.source_cells = src.size();
    if (coarse && best.score < options.min_coarse_score) break;
  }
  result.score = best.score;
  // Replace yaw and x, y of the guess; keep its tilt and z.
  result.T_target_source.linear() =
      Eigen::AngleAxisd(best.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_tilt;
  result.T_target_source.translation() = Eigen::Vector3d(best.x, best.y, guess.translation().z());
  return result;
}

}  // namespace topomap::mapping
