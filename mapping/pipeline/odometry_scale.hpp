#pragma once
/// \file
/// The scale and the yaw drift of a given odometry (`--poses`), calibrated from the keyframes' own clouds.
///
/// An odometry that is not the lidar's (wheels, an INS, a visual odometry without scale) is often short
/// or long by a constant fraction of the distance driven: a wheel radius off by 1 % makes every step 1 %
/// long. Loop closures cannot see it: a closed loop scaled about any point is still closed, and a
/// revisit's measurement is near identity whatever the scale. So each new keyframe's cloud is registered
/// onto the previous keyframe's (point-to-plane ICP, mapping/odometry/icp_registration.hpp, started at
/// the odometry's own motion), and the registered length of the motion along its direction, over the
/// odometry's, is one measurement of the scale. Only links whose surfaces face the direction of motion
/// count (a street's walls alone say nothing along the street), weighted by how many do; the estimate is
/// their weighted median, robust to the links that slid. The same links measure the odometry's yaw drift
/// per metre (unequal wheel radii turn every metre by the same angle), as the median of the registered
/// turn minus the odometry's, over the length. Each is applied only once it differs from the metric
/// odometry's (scale 1, yaw 0) by more than 3 of its standard errors.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "mapping/odometry/voxel_hash_map.hpp"

namespace topomap::mapping {

struct ScaleLinkOptions {
  double map_voxel_m = 1.0;         ///< voxel of the previous keyframe's map (ICP neighbourhood), m
  double scan_voxel_m = 1.5;        ///< the new keyframe's cloud is registered at this resolution, m
  double min_motion_m = 2.0;        ///< shorter motions measure the scale too coarsely
  double max_bias = 0.05;           ///< ratios outside [1 - max_bias, 1 + max_bias] are not used
  double max_yaw_step_rad = 0.02;   ///< links turning more than this from the odometry: not used for yaw
  double min_along_normals = 20.0;  ///< surface normals (of <= 2000 sampled pairs) along the motion, weighted
                                    ///< by cos^2: fewer leave the length unobserved
  /// Every keyframe is linked until this many links were used; from then on one keyframe in
  /// `link_every` (a bias that drifts, with temperature or load, drifts over kilometres, not metres).
  std::size_t dense_links = 40;
  std::size_t link_every = 4;
};

/// What one link says of the odometry's scale and yaw drift.
struct ScaleLink {
  bool used = false;
  std::string why;      ///< why not used; empty when used
  double ratio = 1.0;   ///< registered length along the motion over the odometry's length
  double weight = 0.0;  ///< sum over sampled pairs of (n . u)^2, u the direction of motion
  /// Registered yaw minus the odometry's (about the sensor's z axis) over the motion's length, rad/m;
  /// `yaw_used` when the registration converged on a motion of at least min_motion_m and turned at most
  /// max_yaw_step_rad from the odometry (whatever the scale's verdict).
  double yaw_per_m = 0.0;
  bool yaw_used = false;
};

/// The previous keyframe's cloud (its sensor frame, m) as the map a link registers onto.
VoxelHashMap scale_link_map(const std::vector<Eigen::Vector3d>& points_previous,
                            const ScaleLinkOptions& options);

/// Registers `points_new` (the new keyframe's cloud, its sensor frame, m) onto `map_previous` from the
/// odometry's motion `T_previous_new` and measures the ratio of the lengths along that motion and the
/// difference of the turns.
ScaleLink measure_scale_link(const VoxelHashMap& map_previous, const std::vector<Eigen::Vector3d>& points_new,
                             const Eigen::Isometry3d& T_previous_new, const ScaleLinkOptions& options);

/// A weighted median of (value, weight) pairs, its standard error from their spread (1.2533 * 1.4826 *
/// the weighted median absolute deviation / sqrt(n)), and whether it differs from `reference` by more
/// than `significance` standard errors.
struct SignificantMedian {
  double median = 0.0, standard_error = 0.0;
  bool significant = false;
};
SignificantMedian significant_median(const std::vector<std::pair<double, double>>& values, double reference,
                                     double significance);

/// The weighted median of the used links' ratios, the factor that makes the odometry metric, once it
/// differs from 1 by more than kSignificance of its standard errors (1 until then); the same for the
/// median yaw drift (0 until then).
class OdometryScale {
 public:
  /// The median is taken as differing from 1 beyond noise from this many standard errors on.
  static constexpr double kSignificance = 3.0;

  /// Until `min_links` links were used the scale is 1 (too few to tell a bias from noise).
  explicit OdometryScale(std::size_t min_links = 10) : min_links_(min_links) {}

  void add(const ScaleLink& link);
  double scale() const { return scale_; }
  /// Of the weighted median, from the links' spread (0 before min_links links).
  double standard_error() const { return standard_error_; }
  /// Rad a metre to add to the odometry's yaw: the median of the links' yaw_per_m once significant.
  double yaw_per_m() const { return yaw_per_m_; }
  std::size_t yaw_links_used() const { return yaws_.size(); }
  std::size_t links_used() const { return ratios_.size(); }

 private:
  std::size_t min_links_;
  std::vector<std::pair<double, double>> ratios_;  ///< (ratio, weight)
  double scale_ = 1.0;
  double standard_error_ = 0.0;
  std::vector<std::pair<double, double>> yaws_;  ///< (yaw_per_m, 1): every link counts alike
  double yaw_per_m_ = 0.0;
};

/// What a keyframe manager runs: one link per new keyframe, onto the previous keyframe's cloud.
class ScaleCalibration {
 public:
  explicit ScaleCalibration(const ScaleLinkOptions& options, std::size_t min_links = 10)
      : options_(options), estimate_(min_links) {}

  /// The new keyframe's cloud (its sensor frame, m) and the odometry's motion from the previous
  /// keyframe (null for the first keyframe). Measures the link when the schedule asks for it
  /// (ScaleLinkOptions::dense_links, link_every); otherwise the link's `why` says so.
  ScaleLink add_keyframe(const std::vector<Eigen::Vector3d>& points_local,
                         const Eigen::Isometry3d* T_previous_new);

  double scale() const { return estimate_.scale(); }
  double yaw_per_m() const { return estimate_.yaw_per_m(); }
  std::size_t links_measured() const { return links_measured_; }
  std::size_t links_used() const { return estimate_.links_used(); }

 private:
  ScaleLinkOptions options_;
  OdometryScale estimate_;
  std::optional<VoxelHashMap> previous_;  ///< the last keyframe's cloud, when the next link is measured
  std::size_t keyframes_ = 0;
  std::size_t links_measured_ = 0;
};

/// `T` with its translation multiplied by `scale` (the rotation unchanged).
inline Eigen::Isometry3d scale_translation(Eigen::Isometry3d T, double scale) {
  T.translation() *= scale;
  return T;
}

/// An odometry motion `T` made metric: its translation times `scale`, its rotation turned by
/// `yaw_per_m` rad a metre of its length about its start frame's z axis.
inline Eigen::Isometry3d calibrated_motion(Eigen::Isometry3d T, double scale, double yaw_per_m) {
  if (yaw_per_m != 0.0)
    T.linear() =
        Eigen::AngleAxisd(yaw_per_m * T.translation().norm(), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        T.linear();
  T.translation() *= scale;
  return T;
}

}  // namespace topomap::mapping
