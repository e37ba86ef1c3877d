#include "tools/simulate/ground_passes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace topomap::simulate {

namespace {

/// The track's points on a hash grid of `cell`-metre squares (x-y), for neighbour queries.
class TrackGrid {
 public:
  TrackGrid(const GroundTrack& track, double cell) : cell_(cell) {
    for (std::size_t i = 0; i < track.points.size(); ++i) cells_[key(cell_of(track.points[i]))].push_back(i);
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

/// Ground points a and b, `along` metres apart along the path, cannot share one heightfield.
bool heights_conflict(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double along,
                      const GroundPassOptions& o) {
  const double xy = (a.head<2>() - b.head<2>()).norm();
  if (xy >= o.conflict_radius) return false;
  const double grade_rise = along > o.conflict_separation ? 0.0 : o.max_grade * xy;
  return std::abs(a.z() - b.z()) > o.conflict_height + grade_rise;
}

}  // namespace

GroundTrack ground_track(const io::Poses& T_world_lidar, const std::vector<double>& along_of_pose,
                         const std::vector<PathSample>& path, double sensor_height, std::size_t stride) {
  GroundTrack track;
  if (T_world_lidar.empty()) return track;
  const auto add = [&track](const Eigen::Vector3d& point, double along) {
    track.points.push_back(point);
    track.along.push_back(along);
  };
  std::size_t step = 0;
  for (const PathSample& s : path)
    if (s.along < 0.0 && step++ % stride == 0) add(s.position - sensor_height * s.up, s.along);
  // Metres: a pose this close to the last point kept adds nothing to a ground of 2 m cells.
  constexpr double kThinXy = 2.0, kThinZ = 0.05;
  for (std::size_t i = 0; i < T_world_lidar.size(); ++i) {
    // Straight down (world z), not along the sensor's tilted z axis: the height above the ground is
    // measured vertically, and on KITTI 08's 45 % ramp (frames 0-25) the two differ by 0.4 m.
    const Eigen::Vector3d g = T_world_lidar[i].translation() - sensor_height * Eigen::Vector3d::UnitZ();
    const bool interior = i > 0 && i + 1 < T_world_lidar.size();
    if (interior && (g.head<2>() - track.points.back().head<2>()).norm() < kThinXy &&
        std::abs(g.z() - track.points.back().z()) < kThinZ)
      continue;
    add(g, along_of_pose[i]);
  }
  step = 0;
  for (const PathSample& s : path)
    if (s.along > along_of_pose.back() && step++ % stride == 0)
      add(s.position - sensor_height * s.up, s.along);
  return track;
}

std::vector<std::size_t> pass_starts(const GroundTrack& track, const GroundPassOptions& options) {
  std::vector<std::size_t> starts;
  if (track.points.empty()) return starts;
  starts.push_back(0);
  const TrackGrid grid(track, options.conflict_radius);
  for (std::size_t k = 1; k < track.points.size(); ++k) {
    bool conflict = false;
    grid.for_each_near(track.points[k], [&](std::size_t j) {
      if (j < starts.back() || j >= k) return;  // earlier points of the current pass only
      conflict = conflict ||
                 heights_conflict(track.points[j], track.points[k], track.along[k] - track.along[j], options);
    });
    if (conflict) starts.push_back(k);
  }
  return starts;
}

GroundPasses ground_passes(const GroundTrack& track, const std::vector<double>& along_of_pose,
                           const GroundPassOptions& options) {
  if (track.points.empty()) throw std::invalid_argument("ground_passes: no trajectory points");
  const std::vector<std::size_t> starts = pass_starts(track, options);
  const std::size_t n = track.points.size();
  std::vector<std::uint32_t> pass_of_point(n);
  for (std::size_t p = 0; p < starts.size(); ++p) {
    const std::size_t end = p + 1 < starts.size() ? starts[p + 1] : n;
    std::fill(pass_of_point.begin() + static_cast<std::ptrdiff_t>(starts[p]),
              pass_of_point.begin() + static_cast<std::ptrdiff_t>(end), static_cast<std::uint32_t>(p));
  }
  const TrackGrid grid(track, options.conflict_radius);
  GroundPasses out;
  for (std::size_t p = 0; p < starts.size(); ++p) {
    std::vector<Eigen::Vector3d> own, heights;
    for (std::size_t i = 0; i < n; ++i) {
      if (pass_of_point[i] == p) {
        own.push_back(track.points[i]);
        heights.push_back(track.points[i]);
        continue;
      }
      bool conflict = false;
      grid.for_each_near(track.points[i], [&](std::size_t j) {
        conflict = conflict || (pass_of_point[j] == p &&
                                heights_conflict(track.points[i], track.points[j],
                                                 std::abs(track.along[i] - track.along[j]), options));
      });
      if (!conflict) heights.push_back(track.points[i]);
    }
    out.grounds.push_back(
        ground_under_trajectory(heights, own, options.radius, options.cell, options.smoothing));
    // The first pass also holds everything before the path starts (the extension behind the first pose).
    out.begin_along.push_back(p == 0 ? -std::numeric_limits<double>::infinity() : track.along[starts[p]]);
  }
  for (const double along : along_of_pose) {
    const auto after = std::upper_bound(out.begin_along.begin(), out.begin_along.end(), along);
    out.pass_of_pose.push_back(static_cast<std::uint32_t>(after - out.begin_along.begin() - 1));
  }
  return out;
}

std::optional<double> lowest_ground_at(const std::vector<GroundHeightfield>& grounds, double x, double y) {
  std::optional<double> lowest;
  for (const GroundHeightfield& g : grounds) {
    const std::optional<double> z = g.height_at(x, y);
    if (z && (!lowest || *z < *lowest)) lowest = z;
  }
  return lowest;
}

}  // namespace topomap::simulate
