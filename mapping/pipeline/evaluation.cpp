#include "mapping/pipeline/evaluation.hpp"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "mapping/geometry/reproject.hpp"
#include "mapping/odometry/cell_hash.hpp"

namespace topomap::mapping {

namespace {

const Eigen::Isometry3d& truth_at(const io::Poses& truth, std::size_t frame) {
  if (frame >= truth.size()) {
    throw std::out_of_range("evaluation: keyframe at frame " + std::to_string(frame) +
                            " but the ground truth has " + std::to_string(truth.size()) + " poses");
  }
  return truth[frame];
}

/// T_truth_estimate from the first keyframe.
Eigen::Isometry3d alignment(const TopoMap& map, const io::Poses& truth, PoseSet which) {
  const Keyframe& first = map.keyframes.front();
  return truth_at(truth, first.frame_index) * keyframe_pose(first, which).inverse();
}

}  // namespace

double ate_rmse(const TopoMap& map, const io::Poses& truth, PoseSet which) {
  if (map.keyframes.empty()) return 0.0;
  const Eigen::Isometry3d T_truth_estimate = alignment(map, truth, which);
  double sum = 0.0;
  for (const auto& kf : map.keyframes) {
    const Eigen::Vector3d error = (T_truth_estimate * keyframe_pose(kf, which)).translation() -
                                  truth_at(truth, kf.frame_index).translation();
    sum += error.squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(map.keyframes.size()));
}

TopoMap placed_by_odometry(const TopoMap& map) {
  TopoMap copy = map;
  io::Poses poses;
  for (const auto& kf : map.keyframes) poses.push_back(kf.T_world_keyframe_odometry);
  reproject(copy, poses);
  return copy;
}

TopoMap placed_by_truth(const TopoMap& map, const io::Poses& truth) {
  TopoMap copy = map;
  if (map.keyframes.empty()) return copy;
  const Eigen::Isometry3d T_estimate_truth = alignment(map, truth, PoseSet::optimised).inverse();
  io::Poses poses;
  for (const auto& kf : map.keyframes) poses.push_back(T_estimate_truth * truth_at(truth, kf.frame_index));
  reproject(copy, poses);
  return copy;
}

std::optional<std::size_t> points_inside(const TopoMap& map, const io::Poses& truth,
                                         const std::vector<Eigen::Vector3d>& surface, double depth,
                                         const StopRequested& stop) {
  const auto stopped = [&stop] { return stop && stop(); };
  if (map.keyframes.empty()) return std::size_t{0};
  // The map's world is the estimate's; bring the surface into it once.
  const Eigen::Isometry3d T_estimate_truth = alignment(map, truth, PoseSet::optimised).inverse();
  constexpr double kCell = 4.0;  // metres; a polytope's box spans a few cells
  std::unordered_map<Eigen::Vector3i, std::vector<std::uint32_t>, CellHash> grid;
  std::vector<Eigen::Vector3d> points;
  points.reserve(surface.size());
  constexpr std::size_t kStopCheckEvery = 65536;  // samples between two looks at `stop`
  for (const auto& s : surface) {
    if (points.size() % kStopCheckEvery == 0 && stopped()) return std::nullopt;
    points.push_back(T_estimate_truth * s);
    const Eigen::Vector3i c = (points.back() / kCell).array().floor().cast<int>();
    grid[c].push_back(static_cast<std::uint32_t>(points.size() - 1));
  }
  std::vector<char> inside(points.size(), 0);
  for (const auto& polytope : map.polytopes) {
    if (stopped()) return std::nullopt;
    const Eigen::Vector3i lo = (polytope.aabb_min / kCell).array().floor().cast<int>();
    const Eigen::Vector3i hi = (polytope.aabb_max / kCell).array().floor().cast<int>();
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          const auto cell = grid.find(Eigen::Vector3i(x, y, z));
          if (cell == grid.end()) continue;
          for (std::uint32_t i : cell->second) {
            if (!inside[i] && polytope.contains(points[i], -depth)) inside[i] = 1;
          }
        }
  }
  std::size_t count = 0;
  for (char c : inside) count += static_cast<std::size_t>(c);
  return count;
}

}  // namespace topomap::mapping
