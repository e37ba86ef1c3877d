#pragma once
/// \file
/// Lidar odometry by registration, for sequences without poses. `odometry: icp` (the default): robust
/// point-to-point ICP onto a voxel-hash local map (icp_odometry.hpp, after KISS-ICP); `odometry: gicp`:
/// PCL registration onto the last few registered scans. Both start from a constant-velocity guess.
/// A frame whose geometry leaves a direction of translation unobserved (a corridor's axis) takes the
/// prediction along it and is reported, not failed. A frame whose registration fails (no convergence, too
/// few points, a speed above
/// odometry_max_speed) keeps the prediction and is reported and counted; more than
/// odometry_max_consecutive_failures in a row throw std::runtime_error: the trajectory is lost.

#include <Eigen/Geometry>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mapping/config/config.hpp"

namespace topomap::mapping {

class IcpOdometry;

/// What the odometry did, for metrics.json.
struct OdometryStats {
  std::size_t frames = 0;          ///< scans given to add()
  std::size_t failures = 0;        ///< frames whose registration failed (the prediction was kept)
  std::size_t degenerate = 0;      ///< icp: frames registered with a direction of translation unobserved
  double seconds = 0.0;            ///< wall time spent in add(), seconds
  std::size_t max_map_points = 0;  ///< icp: most points the local map held (its memory bound), else 0
  std::size_t icp_iterations = 0;  ///< icp: Gauss-Newton iterations summed over frames
  /// icp: wall seconds summed over frames in the stages of a frame: both voxel downsamplings, the ICP
  /// (correspondence search and solve), adding the scan to the local map and cropping it.
  double downsample_seconds = 0.0, registration_seconds = 0.0, map_update_seconds = 0.0;
};

class ScanOdometry {
 public:
  /// Receives one line per failed frame. Empty: the first few are written to standard error.
  using Report = std::function<void(const std::string&)>;
  explicit ScanOdometry(const MappingConfig& config, Report report = {});
  ~ScanOdometry();
  ScanOdometry(ScanOdometry&&) noexcept;
  ScanOdometry& operator=(ScanOdometry&&) noexcept;

  /// Pose of this scan in the frame of the first scan. `scan_local`: lidar frame, metres. Scans are
  /// taken as 0.1 s apart (10 Hz) and named by their position among the scans given.
  Eigen::Isometry3d add(const std::vector<Eigen::Vector3d>& scan_local);
  /// The same, with the frame's index in the sequence (for messages) and its time in seconds (for the
  /// speed check).
  Eigen::Isometry3d add(const std::vector<Eigen::Vector3d>& scan_local, std::size_t frame, double time_s);

  std::size_t failed_registrations() const { return stats_.failures; }
  const OdometryStats& stats() const { return stats_; }

 private:
  /// Registered pose, or nothing (and why) when the registration failed.
  std::pair<std::optional<Eigen::Isometry3d>, std::string> register_gicp(
      const std::vector<Eigen::Vector3d>& scan, const Eigen::Isometry3d& guess) const;
  Eigen::Isometry3d add_gicp(const std::vector<Eigen::Vector3d>& scan_local, std::string& why, double dt);
  std::string too_fast(const Eigen::Isometry3d& T_world_current, double dt) const;
  void failed(std::size_t frame, const std::string& why);
  void report(std::size_t frame, const std::string& what);

  static constexpr std::size_t kLocalMapScans = 5;
  MappingConfig config_;
  Report report_;
  std::unique_ptr<IcpOdometry> icp_;
  std::deque<std::vector<Eigen::Vector3d>> local_map_world_;  ///< gicp: downsampled scans, odometry frame
  Eigen::Isometry3d T_world_last_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  ///< gicp: T_last_current of the last step
  std::optional<double> last_time_;
  std::size_t consecutive_failures_ = 0, first_failed_frame_ = 0, reports_ = 0;
  OdometryStats stats_;
};

/// One metrics.json entry; `count`: write it as an integer.
struct Metric {
  std::string key;
  double value = 0.0;
  bool count = false;
};
/// The metrics.json entries of an odometry run: odometry_seconds, odometry_frames_per_second,
/// odometry_failures, odometry_local_map_points_max (icp: the local map's memory bound; gicp: 0).
std::vector<Metric> odometry_metrics(const OdometryStats& stats);

}  // namespace topomap::mapping
