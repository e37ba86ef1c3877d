#include "tools/simulate/path_samples.hpp"

#include <algorithm>
#include <cmath>

namespace topomap::simulate {

namespace {

Eigen::Vector2d heading_of(const Eigen::Isometry3d& T) {
  const Eigen::Vector2d forward = T.linear().col(0).head<2>();
  return forward.norm() > 1e-9 ? forward.normalized() : Eigen::Vector2d(1.0, 0.0);
}

}  // namespace

std::vector<PathSample> sample_path(const io::Poses& T_world_lidar, double step, double extension) {
  std::vector<PathSample> out;
  if (T_world_lidar.empty()) return out;
  const Eigen::Vector2d t_first = heading_of(T_world_lidar.front());
  const Eigen::Vector3d p_first = T_world_lidar.front().translation();
  const Eigen::Vector3d up_first = T_world_lidar.front().linear().col(2);
  for (double d = extension; d > 0.0; d -= step) {
    out.push_back({p_first - d * Eigen::Vector3d(t_first.x(), t_first.y(), 0.0), t_first, up_first, -d});
  }
  out.push_back({p_first, t_first, up_first, 0.0});
  double driven = 0.0;   // distance from the first pose to pose i - 1
  double carried = 0.0;  // distance driven since the last sample
  for (std::size_t i = 1; i < T_world_lidar.size(); ++i) {
    const Eigen::Vector3d a = T_world_lidar[i - 1].translation();
    const Eigen::Vector3d b = T_world_lidar[i].translation();
    const double length = (b - a).norm();
    const Eigen::Vector2d tangent = (b - a).head<2>().norm() > 1e-6
                                        ? Eigen::Vector2d((b - a).head<2>().normalized())
                                        : heading_of(T_world_lidar[i]);
    double at = step - carried;
    const Eigen::Vector3d up = T_world_lidar[i - 1].linear().col(2);
    for (; at <= length; at += step) out.push_back({a + (at / length) * (b - a), tangent, up, driven + at});
    carried = length - (at - step);
    driven += length;
  }
  const Eigen::Vector2d t_last = heading_of(T_world_lidar.back());
  const Eigen::Vector3d p_last = T_world_lidar.back().translation();
  const Eigen::Vector3d up_last = T_world_lidar.back().linear().col(2);
  for (double d = step; d <= extension; d += step) {
    out.push_back({p_last + d * Eigen::Vector3d(t_last.x(), t_last.y(), 0.0), t_last, up_last, driven + d});
  }
  return out;
}

PathIndex::PathIndex(const std::vector<PathSample>& samples, double cell_size) : cell_(cell_size) {
  for (const PathSample& s : samples) {
    const int ix = static_cast<int>(std::floor(s.position.x() / cell_));
    const int iy = static_cast<int>(std::floor(s.position.y() / cell_));
    cells_[key(ix, iy)].push_back(s.position.head<2>());
  }
}

double PathIndex::distance_to_path(const Footprint& footprint, double limit) const {
  const double reach = footprint.bounding_radius() + limit;
  const int x0 = static_cast<int>(std::floor((footprint.center.x() - reach) / cell_));
  const int x1 = static_cast<int>(std::floor((footprint.center.x() + reach) / cell_));
  const int y0 = static_cast<int>(std::floor((footprint.center.y() - reach) / cell_));
  const int y1 = static_cast<int>(std::floor((footprint.center.y() + reach) / cell_));
  double best = limit;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const auto it = cells_.find(key(ix, iy));
      if (it == cells_.end()) continue;
      for (const Eigen::Vector2d& p : it->second) best = std::min(best, footprint.distance_to(p));
    }
  }
  return best;
}

}  // namespace topomap::simulate
