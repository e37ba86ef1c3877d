#pragma once
/// \file
/// The mapping pipeline, frame by frame: keyframe and polytope whenever the sensor leaves the current
/// polytope, pose-graph node and odometry edge, loop closure, solve, whole-map deformation.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mapping/config/config.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::posegraph {
class PoseGraph;
}

namespace topomap::mapping {
class PlaceDatabase;
class ScaleCalibration;
}  // namespace topomap::mapping

namespace topomap::mapping {

/// Counters a run reports; every skipped step is counted with its reason.
struct MappingStats {
  std::size_t frames = 0;
  std::size_t loops_accepted = 0, loops_rejected = 0;
  std::size_t solves = 0;
  std::size_t loops_rejected_by_solve = 0;  ///< accepted loops the last solve left out as outliers
  double solve_seconds = 0.0, polytope_seconds = 0.0, registration_seconds = 0.0;
  double descriptor_seconds = 0.0;        ///< describing keyframes and retrieving place matches
  std::size_t loops_from_descriptor = 0;  ///< accepted loops whose candidate came from a descriptor match
  std::size_t loops_descriptor_only = 0;  ///< of those, candidates outside the position search radius
  std::size_t candidates_seeded = 0, candidates_exhaustive = 0;  ///< verifications by how they started
  std::size_t polytope_failures = 0;          ///< keyframes dropped because generation failed
  std::size_t keyframes_unobserved = 0;       ///< keyframes dropped because the scan observed too little
  std::size_t deformation_points_inside = 0;  ///< see ReprojectStats, before repair
  /// See ReprojectStats: polytopes whose rebuilt planes bounded no region (regenerated).
  std::size_t deformation_polytopes_unbuilt = 0;
  std::size_t polytopes_repaired = 0;  ///< regenerated after a deformation left points inside
  /// Overlap LPs solved by the connectivity updates after solves (pairs of unmoved polytopes are kept).
  std::size_t connectivity_pairs_tested = 0;
  /// Given odometry's calibration (mapping/pipeline/odometry_scale.hpp) at the end: the factor applied to
  /// its translations and the yaw drift added; keyframe links registered and used for the scale, their time.
  double odometry_scale = 1.0;
  double odometry_yaw_per_m = 0.0;  ///< yaw added to the given odometry's motions, rad a metre
  std::size_t scale_links = 0, scale_links_used = 0;
  double scale_seconds = 0.0;
  std::map<std::string, std::size_t> skipped;  ///< reason -> count
};

/// "" when `scan_local` (lidar frame, metres) observed enough of the sensor's surroundings to make a
/// keyframe under `config` (keyframe_min_points, keyframe_min_azimuth_coverage; points nearer than
/// max(0.05 m, min_point_range) do not count); otherwise why not, in the user's terms. Linear in the points.
std::string why_unobserved(const std::vector<Eigen::Vector3d>& scan_local, const MappingConfig& config);

class KeyframeManager {
 public:
  /// `log` receives one line per notable event (loop accepted, polytope failure); may be empty.
  KeyframeManager(const MappingConfig& config, std::function<void(const std::string&)> log = {});
  ~KeyframeManager();

  /// Processes one frame: `scan_local` in the lidar frame (metres), `T_odom_lidar` its odometry pose,
  /// `frame_index` and `time` (s) as in the sequence. A frame that needs a keyframe but whose scan
  /// observed too little (why_unobserved) makes none: counted in keyframes_unobserved, the next frame
  /// tries again. So no polytope claims space its scan never measured.
  /// `odometry_from_lidar`: the pose comes from the lidar odometry (metric already), not from a given
  /// odometry, whose scale and yaw drift the manager calibrates (odometry_scale_calibration).
  void add_frame(std::size_t frame_index, double time, const std::vector<Eigen::Vector3d>& scan_local,
                 const Eigen::Isometry3d& T_odom_lidar, bool odometry_from_lidar = false);

  /// Brings the map to the final odometry calibration (one more solve when the scale or the yaw drift
  /// changed since the last solve) and the connectivity up to date.
  void finish();

  const TopoMap& map() const { return map_; }
  TopoMap& map() { return map_; }
  const MappingStats& stats() const { return stats_; }
  const std::vector<std::pair<KeyframeId, KeyframeId>>& loops() const { return loops_; }

 private:
  bool needs_keyframe(const Eigen::Vector3d& position_world, const Eigen::Vector3d& velocity) const;
  void make_keyframe(std::size_t frame_index, double time, const std::vector<Eigen::Vector3d>& scan_local,
                     const Eigen::Isometry3d& T_odom_lidar, const Eigen::Isometry3d& T_world_lidar);
  /// The pose in the world of a frame at odometry pose `T_odom_lidar`, its motion calibrated.
  Eigen::Isometry3d world_pose(const Eigen::Isometry3d& T_odom_lidar) const;
  void calibrate_scale(const Keyframe& added, const Eigen::Isometry3d* T_prev_added);
  bool close_loops(KeyframeId current);
  void solve_and_deform();

  MappingConfig config_;
  std::function<void(const std::string&)> log_;
  TopoMap map_;
  std::unique_ptr<posegraph::PoseGraph> graph_;
  std::unique_ptr<PlaceDatabase> places_;    ///< keyframe descriptors; null when loop_descriptor is off
  std::unique_ptr<ScaleCalibration> scale_;  ///< null when off, or for the lidar's own odometry
  /// The odometry calibration the last solve used (1 and 0 before any).
  double solved_scale_ = 1.0;
  double solved_yaw_ = 0.0;
  bool scale_decided_ = false;  ///< whether the first frame said where the odometry comes from
  /// Per polytope: how far it moved since its overlaps were last tested (a bound, m).
  std::vector<double> unchecked_move_m_;
  std::size_t connected_polytopes_ = 0;  ///< polytopes when the connectivity was last updated
  std::vector<std::pair<KeyframeId, KeyframeId>> loops_;
  MappingStats stats_;
  /// T_world_odom: maps odometry poses into the corrected world (identity until the first solve).
  Eigen::Isometry3d T_world_odom_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  bool has_current_polytope_ = false;
  PolytopeId current_polytope_ = 0;
};

}  // namespace topomap::mapping
