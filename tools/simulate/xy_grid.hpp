#pragma once
/// \file
/// Points on a hash grid of square x-y cells, for "every point within r in x-y" queries (the ground's
/// passes and the height reconciliation of the trajectory).

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace topomap::simulate {

class XyGrid {
 public:
  /// `cell`: the cell edge in metres, at least the radius of the queries.
  XyGrid(const std::vector<Eigen::Vector3d>& points, double cell) : cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(cell_of(points[i]))].push_back(i);
  }
  /// Calls f(j) for every point j in the 3 x 3 cells around p (a superset of those within `cell`).
  template <typename F>
  void for_each_near(const Eigen::Vector3d& p, F&& f) const {
    const Eigen::Vector2i c = cell_of(p);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find(key(c + Eigen::Vector2i(dx, dy)));
        if (it == cells_.end()) continue;
        for (const std::size_t j : it->second) f(j);
      }
  }

 private:
  Eigen::Vector2i cell_of(const Eigen::Vector3d& p) const {
    return {static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_))};
  }
  static std::uint64_t key(const Eigen::Vector2i& c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x())) << 32) |
           static_cast<std::uint32_t>(c.y());
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace topomap::simulate
