#include "mapping/pipeline/odometry_scale.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mapping/odometry/icp_registration.hpp"
#include "mapping/odometry/voxel_filter.hpp"

namespace topomap::mapping {

namespace {
/// Points per voxel of a link's map: as the ICP odometry's local map (20), enough for each voxel's plane.
constexpr std::size_t kMapPointsPerVoxel = 20;

std::string describe(const char* what, double value, const char* unit, const char* bound, double limit) {
  std::ostringstream out;
  out << what << " " << value << unit << " " << bound << " " << limit << unit;
  return out.str();
}
}  // namespace

VoxelHashMap scale_link_map(const std::vector<Eigen::Vector3d>& points_previous,
                            const ScaleLinkOptions& options) {
  VoxelHashMap map(options.map_voxel_m, kMapPointsPerVoxel);
  map.add(points_previous);
  return map;
}

ScaleLink measure_scale_link(const VoxelHashMap& map_previous, const std::vector<Eigen::Vector3d>& points_new,
                             const Eigen::Isometry3d& T_previous_new, const ScaleLinkOptions& options) {
  ScaleLink link;
  const double length = T_previous_new.translation().norm();
  if (length < options.min_motion_m) {
    link.why = describe("motion", length, " m", "shorter than", options.min_motion_m);
    return link;
  }
  IcpOptions icp;
  // The odometry's error over one keyframe step is centimetres: a correspondence within one map voxel
  // and a kernel of 0.3 m (as the odometry's own ICP once settled) leave the far pairs out.
  icp.max_correspondence = options.map_voxel_m;
  icp.kernel_scale = 0.3;
  icp.max_iterations = 50;
  icp.convergence = 1e-3;  // m + rad: 0.01 % of a 10 m step, far below the bias measured
  // A used ratio moves the estimate by at most max_bias of the step: farther, the registration slid.
  icp.max_motion = 2.0 * options.max_bias * length + options.map_voxel_m;
  const IcpResult result =
      icp_to_map(voxel_downsample(points_new, options.scan_voxel_m), map_previous, T_previous_new, icp);
  if (!result.converged) {
    link.why = "registration did not converge in " + std::to_string(result.iterations) + " iterations";
    return link;
  }
  // The registered turn over the odometry's, about the start frame's vertical axis.
  const Eigen::Matrix3d turn = result.T_map_scan.linear() * T_previous_new.linear().transpose();
  const double yaw = std::atan2(turn(1, 0), turn(0, 0));
  link.yaw_per_m = yaw / length;
  link.yaw_used = std::abs(yaw) <= options.max_yaw_step_rad;
  const Eigen::Vector3d direction = T_previous_new.translation() / length;
  link.weight = direction.dot(result.normal_scatter * direction);
  link.ratio = direction.dot(result.T_map_scan.translation()) / length;
  if (link.weight < options.min_along_normals) {
    link.why =
        describe("surfaces facing the motion", link.weight, "", "fewer than", options.min_along_normals);
  } else if (std::abs(link.ratio - 1.0) > options.max_bias) {
    link.why = describe("length ratio", link.ratio, "", "outside 1 +-", options.max_bias);
  } else {
    link.used = true;
  }
  return link;
}

ScaleLink ScaleCalibration::add_keyframe(const std::vector<Eigen::Vector3d>& points_local,
                                         const Eigen::Isometry3d* T_previous_new) {
  ScaleLink link;
  link.why = "not scheduled";
  if (T_previous_new && previous_) {
    link = measure_scale_link(*previous_, points_local, *T_previous_new, options_);
    ++links_measured_;
    estimate_.add(link);
  }
  previous_.reset();
  ++keyframes_;
  const std::size_t every = std::max<std::size_t>(1, options_.link_every);
  if (estimate_.links_used() < options_.dense_links || keyframes_ % every == 0)
    previous_ = scale_link_map(points_local, options_);
  return link;
}

namespace {
/// Weighted median of (value, weight) pairs: the smallest value at which the weights at or below it
/// reach half the total.
double weighted_median(std::vector<std::pair<double, double>> values) {
  std::sort(values.begin(), values.end());
  double total = 0.0;
  for (const auto& [value, weight] : values) total += weight;
  double below = 0.0;
  for (const auto& [value, weight] : values) {
    below += weight;
    if (below >= 0.5 * total) return value;
  }
  return values.empty() ? 0.0 : values.back().first;
}
}  // namespace

SignificantMedian significant_median(const std::vector<std::pair<double, double>>& values, double reference,
                                     double significance) {
  SignificantMedian out;
  if (values.empty()) return out;
  out.median = weighted_median(values);
  // The standard error from the values' own spread: 1.4826 MAD is the standard deviation of normal
  // noise, and a median's error is 1.2533 times a mean's.
  std::vector<std::pair<double, double>> deviations;
  deviations.reserve(values.size());
  for (const auto& [value, weight] : values) deviations.emplace_back(std::abs(value - out.median), weight);
  out.standard_error =
      1.2533 * 1.4826 * weighted_median(deviations) / std::sqrt(static_cast<double>(values.size()));
  out.significant = std::abs(out.median - reference) > significance * out.standard_error;
  return out;
}

void OdometryScale::add(const ScaleLink& link) {
  if (link.yaw_used) yaws_.emplace_back(link.yaw_per_m, 1.0);
  if (link.used) ratios_.emplace_back(link.ratio, link.weight);
  // A metric odometry keeps scale 1 and yaw 0 unless the links show otherwise beyond their noise: the
  // median of links around 1 wanders by a few 1e-4, which over a kilometre would bend a right trajectory
  // by decimetres.
  if (link.used && ratios_.size() >= min_links_) {
    const SignificantMedian ratio = significant_median(ratios_, 1.0, kSignificance);
    standard_error_ = ratio.standard_error;
    scale_ = ratio.significant ? ratio.median : 1.0;
  }
  if (link.yaw_used && yaws_.size() >= min_links_) {
    const SignificantMedian yaw = significant_median(yaws_, 0.0, kSignificance);
    yaw_per_m_ = yaw.significant ? yaw.median : 0.0;
  }
}

}  // namespace topomap::mapping
