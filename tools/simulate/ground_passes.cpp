#include "tools/simulate/ground_passes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace topomap::simulate {

bool heights_conflict(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double along,
                      const Eigen::Vector2d& slope_a, const GroundPassOptions& o) {
  const Eigen::Vector2d offset = (b - a).head<2>();
  const double xy = offset.norm();
  if (xy >= o.conflict_radius) return false;
  if (along > o.conflict_separation) return std::abs(b.z() - a.z() - slope_a.dot(offset)) > o.conflict_height;
  return std::abs(a.z() - b.z()) > o.conflict_height + o.max_grade * xy;
}

namespace {

/// Half the stretch of path over which a point's road grade is measured, metres.
constexpr double kGradeHalfWindow_m = 5.0;

}  // namespace

std::vector<Eigen::Vector2d> road_slopes(const std::vector<Eigen::Vector3d>& points,
                                         const std::vector<double>& along, double max_grade) {
  std::vector<Eigen::Vector2d> slope(points.size(), Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto lo = std::lower_bound(along.begin(), along.end(), along[i] - kGradeHalfWindow_m);
    const auto hi = std::upper_bound(along.begin(), along.end(), along[i] + kGradeHalfWindow_m) - 1;
    const Eigen::Vector3d d = points[static_cast<std::size_t>(hi - along.begin())] -
                              points[static_cast<std::size_t>(lo - along.begin())];
    const double run = d.head<2>().norm();
    if (run < kGradeHalfWindow_m) continue;
    slope[i] = std::clamp(d.z() / run, -max_grade, max_grade) * d.head<2>() / run;
  }
  return slope;
}

GroundTrack ground_track(const io::Poses& T_world_lidar, const std::vector<double>& along_of_pose,
                         const std::vector<PathSample>& path, double sensor_height, std::size_t stride,
                         double max_grade) {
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
  track.slope = road_slopes(track.points, track.along, max_grade);
  return track;
}

std::vector<std::size_t> pass_starts(const GroundTrack& track, const GroundPassOptions& options) {
  std::vector<std::size_t> starts;
  if (track.points.empty()) return starts;
  starts.push_back(0);
  const XyGrid grid(track.points, options.conflict_radius);
  for (std::size_t k = 1; k < track.points.size(); ++k) {
    bool conflict = false;
    grid.for_each_near(track.points[k], [&](std::size_t j) {
      if (j < starts.back() || j >= k) return;  // earlier points of the current pass only
      conflict = conflict || heights_conflict(track.points[j], track.points[k],
                                              track.along[k] - track.along[j], track.slope[j], options);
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
  const XyGrid grid(track.points, options.conflict_radius);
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
        if (conflict || pass_of_point[j] != p) return;
        const std::size_t first = std::min(i, j), second = std::max(i, j);  // the track is in path order
        conflict = heights_conflict(track.points[first], track.points[second],
                                    track.along[second] - track.along[first], track.slope[first], options);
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
