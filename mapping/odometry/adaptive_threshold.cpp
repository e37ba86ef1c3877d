#include "mapping/odometry/adaptive_threshold.hpp"

#include <algorithm>
#include <cmath>

namespace topomap::mapping {

AdaptiveThreshold::AdaptiveThreshold(double initial, double min_deviation, double max_range,
                                     std::size_t window)
    : initial_(initial),
      min_deviation_(min_deviation),
      max_range_(max_range),
      window_(std::max<std::size_t>(window, 1)) {}

double AdaptiveThreshold::displacement(const Eigen::Isometry3d& deviation) const {
  const double angle = Eigen::AngleAxisd(deviation.rotation()).angle();  // radians, in [0, pi]
  return deviation.translation().norm() + 2.0 * max_range_ * std::sin(0.5 * angle);
}

void AdaptiveThreshold::update(const Eigen::Isometry3d& deviation) {
  const double d = displacement(deviation);
  if (!std::isfinite(d) || d <= min_deviation_) return;
  ++samples_;
  // A running mean for the first `window_` samples, then an exponential one with the same weight.
  const double weight = 1.0 / static_cast<double>(std::min(samples_, window_));
  mean_square_ += weight * (d * d - mean_square_);
}

double AdaptiveThreshold::threshold() const {
  return samples_ == 0 ? initial_ : std::sqrt(mean_square_);
}

}  // namespace topomap::mapping
