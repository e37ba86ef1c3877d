#include "mapping/pipeline/kitti_drift.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace topomap::mapping {

namespace {

constexpr std::size_t kStep = 10;  // frames between segment starts (the devkit's step_size)
constexpr double kLengths[] = {100, 200, 300, 400, 500, 600, 700, 800};  // metres
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

}  // namespace

KittiDrift kitti_drift(const io::Poses& truth, const io::Poses& estimate) {
  if (truth.size() != estimate.size())
    throw std::invalid_argument("kitti_drift: " + std::to_string(truth.size()) + " true poses but " +
                                std::to_string(estimate.size()) + " estimated ones");
  std::vector<double> along(truth.size(), 0.0);  // distance driven up to each frame, metres
  for (std::size_t i = 1; i < truth.size(); ++i)
    along[i] = along[i - 1] + (truth[i].translation() - truth[i - 1].translation()).norm();
  KittiDrift out;
  double translation = 0.0, rotation = 0.0;
  for (std::size_t first = 0; first < truth.size(); first += kStep) {
    for (const double length : kLengths) {
      // The first frame farther along than `length` from `first`.
      const auto it = std::upper_bound(along.begin() + static_cast<std::ptrdiff_t>(first), along.end(),
                                       along[first] + length);
      if (it == along.end()) continue;
      const std::size_t last = static_cast<std::size_t>(it - along.begin());
      const Eigen::Isometry3d true_motion = truth[first].inverse() * truth[last];
      const Eigen::Isometry3d estimated_motion = estimate[first].inverse() * estimate[last];
      const Eigen::Isometry3d error = estimated_motion.inverse() * true_motion;
      const double cos_angle = std::clamp(0.5 * (error.rotation().trace() - 1.0), -1.0, 1.0);
      translation += error.translation().norm() / length;
      rotation += std::acos(cos_angle) / length;
      ++out.segments;
    }
  }
  if (out.segments > 0) {
    out.translation_percent = 100.0 * translation / static_cast<double>(out.segments);
    out.rotation_deg_per_m = kRadToDeg * rotation / static_cast<double>(out.segments);
  }
  return out;
}

}  // namespace topomap::mapping
