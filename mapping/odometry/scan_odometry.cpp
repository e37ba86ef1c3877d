#include "mapping/odometry/scan_odometry.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "mapping/odometry/icp_odometry.hpp"
#include "mapping/odometry/registration.hpp"
#include "mapping/odometry/voxel_filter.hpp"

namespace topomap::mapping {

namespace {

constexpr double kDefaultFramePeriod = 0.1;    // s: KITTI's 10 Hz, when add() is given no time
constexpr std::size_t kReportLinesShown = 10;  // default report: the first failures, then counted only

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

}  // namespace

ScanOdometry::ScanOdometry(const MappingConfig& config, Report report)
    : config_(config), report_(std::move(report)) {
  if (config_.odometry == OdometryMethod::icp) icp_ = std::make_unique<IcpOdometry>(config_);
}
ScanOdometry::~ScanOdometry() = default;
ScanOdometry::ScanOdometry(ScanOdometry&&) noexcept = default;
ScanOdometry& ScanOdometry::operator=(ScanOdometry&&) noexcept = default;

Eigen::Isometry3d ScanOdometry::add(const std::vector<Eigen::Vector3d>& scan_local) {
  const double time = last_time_ ? *last_time_ + kDefaultFramePeriod : 0.0;
  return add(scan_local, stats_.frames, time);
}

std::string ScanOdometry::too_fast(const Eigen::Isometry3d& T_world_current, double dt) const {
  const double step = (T_world_last_.inverse() * T_world_current).translation().norm();
  if (step <= config_.odometry_max_speed * dt) return "";
  return "implausible motion: " + number(step) + " m in " + number(dt) + " s (" + number(step / dt) +
         " m/s; odometry_max_speed is " + number(config_.odometry_max_speed) + " m/s)";
}

Eigen::Isometry3d ScanOdometry::add(const std::vector<Eigen::Vector3d>& scan_local, std::size_t frame,
                                    double time_s) {
  const auto start = std::chrono::steady_clock::now();
  // A time that does not advance (missing or repeated times.txt entries) falls back to 10 Hz.
  const double dt = last_time_ && time_s > *last_time_ ? time_s - *last_time_ : kDefaultFramePeriod;
  std::string why;
  Eigen::Isometry3d T_world_current;
  if (icp_) {
    const IcpOdometry::Step step =
        icp_->add(scan_local, [&](const Eigen::Isometry3d& T) { return too_fast(T, dt); });
    T_world_current = step.T_world_scan;
    why = step.why;
    if (!step.degenerate.empty()) {
      ++stats_.degenerate;
      report(frame, step.degenerate);
    }
    stats_.max_map_points = std::max(stats_.max_map_points, icp_->map().points());
    stats_.icp_iterations += static_cast<std::size_t>(step.iterations);
    stats_.downsample_seconds += step.downsample_seconds;
    stats_.registration_seconds += step.registration_seconds;
    stats_.map_update_seconds += icp_->last_map_update_seconds();
  } else {
    T_world_current = add_gicp(scan_local, why, dt);
  }
  T_world_last_ = T_world_current;
  last_time_ = time_s;
  ++stats_.frames;
  stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (why.empty()) {
    consecutive_failures_ = 0;
  } else {
    failed(frame, why);
  }
  return T_world_current;
}

void ScanOdometry::report(std::size_t frame, const std::string& what) {
  const std::string line = "odometry: frame " + std::to_string(frame) + ": " + what;
  ++reports_;
  if (report_) {
    report_(line);
  } else if (reports_ <= kReportLinesShown) {
    std::cerr << "\n" << line << "\n";
    if (reports_ == kReportLinesShown)
      std::cerr << "further odometry reports are counted (metrics.json odometry_failures), not listed\n";
  }
}

void ScanOdometry::failed(std::size_t frame, const std::string& why) {
  ++stats_.failures;
  if (consecutive_failures_++ == 0) first_failed_frame_ = frame;
  report(frame, why + "; the constant-velocity prediction is kept");
  if (consecutive_failures_ > static_cast<std::size_t>(config_.odometry_max_consecutive_failures)) {
    throw std::runtime_error("odometry lost at frame " + std::to_string(frame) + ": " +
                             std::to_string(consecutive_failures_) +
                             " frames in a row failed to register (since frame " +
                             std::to_string(first_failed_frame_) + "; odometry_max_consecutive_failures is " +
                             std::to_string(config_.odometry_max_consecutive_failures) + "); last: " + why +
                             ". No map is made from a lost trajectory");
  }
}

std::pair<std::optional<Eigen::Isometry3d>, std::string> ScanOdometry::register_gicp(
    const std::vector<Eigen::Vector3d>& scan, const Eigen::Isometry3d& guess) const {
  std::vector<Eigen::Vector3d> target;
  for (const auto& s : local_map_world_) target.insert(target.end(), s.begin(), s.end());
  RegistrationOptions options;
  options.method = config_.registration;
  options.voxel_size = config_.odometry_voxel_size;
  options.max_correspondence = 1.0;
  const RegistrationResult r = register_clouds(scan, target, guess, options);
  if (!r.converged) return {std::nullopt, to_string(config_.registration) + " registration did not converge"};
  return {r.T_target_source, ""};
}

Eigen::Isometry3d ScanOdometry::add_gicp(const std::vector<Eigen::Vector3d>& scan_local, std::string& why,
                                         double dt) {
  const std::vector<Eigen::Vector3d> scan = voxel_downsample(
      scan_local, config_.odometry_voxel_size, config_.min_point_range, config_.max_point_range);
  const Eigen::Isometry3d predicted = T_world_last_ * velocity_;
  Eigen::Isometry3d T_world_current = predicted;
  if (stats_.frames > 0) {
    auto [registered, reason] = register_gicp(scan, predicted);
    if (registered) reason = too_fast(*registered, dt);
    if (reason.empty())
      T_world_current = *registered;
    else
      why = reason;
  }
  std::vector<Eigen::Vector3d> scan_world;
  scan_world.reserve(scan.size());
  for (const auto& p : scan) scan_world.push_back(T_world_current * p);
  local_map_world_.push_back(std::move(scan_world));
  if (local_map_world_.size() > kLocalMapScans) local_map_world_.pop_front();
  velocity_ = stats_.frames > 0 ? T_world_last_.inverse() * T_world_current : Eigen::Isometry3d::Identity();
  return T_world_current;
}

std::vector<Metric> odometry_metrics(const OdometryStats& stats) {
  return {{"odometry_seconds", stats.seconds, false},
          {"odometry_frames_per_second", static_cast<double>(stats.frames) / std::max(stats.seconds, 1e-9),
           false},
          {"odometry_failures", static_cast<double>(stats.failures), true},
          {"odometry_local_map_points_max", static_cast<double>(stats.max_map_points), true}};
}

}  // namespace topomap::mapping
