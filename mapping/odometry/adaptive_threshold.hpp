#pragma once
/// \file
/// How far the ICP odometry looks for correspondences: a threshold that follows how wrong the
/// constant-velocity prediction has recently been (after KISS-ICP's adaptive threshold). A deviation of
/// the estimated pose from the predicted one is turned into the largest displacement it causes on a point
/// at the sensor's maximum range; the threshold is the root mean square of recent such displacements.

#include <Eigen/Geometry>
#include <cstddef>

namespace topomap::mapping {

class AdaptiveThreshold {
 public:
  /// `initial` (m): the threshold before any deviation was seen. `min_deviation` (m): smaller deviations
  /// are not counted (they say the prediction was right, not how wrong it can be). `max_range` (m): the
  /// lever arm of a rotation error. The mean forgets: after `window` samples each new one weighs 1/window.
  AdaptiveThreshold(double initial, double min_deviation, double max_range, std::size_t window = 100);

  /// The displacement (m) that `deviation` (T_predicted_estimated) causes at most on a point within
  /// max_range: |t| + 2 max_range sin(angle / 2).
  double displacement(const Eigen::Isometry3d& deviation) const;
  /// Counts one frame's deviation of the estimate from the prediction.
  void update(const Eigen::Isometry3d& deviation);
  /// Current threshold, metres (the standard deviation of the prediction error).
  double threshold() const;
  std::size_t samples() const { return samples_; }

 private:
  double initial_, min_deviation_, max_range_;
  std::size_t window_;
  std::size_t samples_ = 0;
  double mean_square_ = 0.0;  ///< m^2
};

}  // namespace topomap::mapping
