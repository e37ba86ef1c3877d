#pragma once
/// \file
/// Every tunable of the mapping pipeline, with the defaults a user gets, and its YAML form. The keys,
/// their ranges, units and meanings are one table (mapping/config/config_keys.cpp) that reading, writing,
/// checking and docs/config.md share.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "polytope/polytope.hpp"

namespace topomap::mapping {

/// Odometry of a sequence without poses: scan-to-map ICP (mapping/odometry/icp_odometry.hpp) or PCL
/// registration.
enum class OdometryMethod { icp, gicp };
/// PCL's registration method (loop verification; odometry with OdometryMethod::gicp).
enum class RegistrationMethod { gicp, icp };
/// Robust loss of loop-closure edges in the pose graph.
enum class LoopLoss { cauchy, huber, none };
/// The name of each value, as config.yaml spells it ("icp").
std::string to_string(OdometryMethod method);
std::string to_string(RegistrationMethod method);
std::string to_string(LoopLoss loss);

struct MappingConfig {
  // Keyframes and polytopes
  double voxel_size = 0.3;                      ///< keyframe cloud resolution, metres
  Eigen::Vector3d box_min{-10.0, -10.0, -1.5};  ///< polytope bounding box around the sensor, lidar frame, m
  Eigen::Vector3d box_max{10.0, 10.0, 1.5};     ///< (the paper's 20 x 20 x 3 m)
  double exit_margin =
      1.0;  ///< a keyframe when the sensor leaves the polytope shrunk by this (at most half its depth), m
  double robot_radius = 0.0;      ///< polytope safety margin around the query, m
  double min_point_range = 0.5;   ///< points nearer the sensor than this are ignored (vehicle returns), m
  double max_point_range = 80.0;  ///< points farther than this are not kept in keyframes, m
  int neighbour_keyframes = 0;    ///< points of this many previous keyframes join a polytope's input
  polytope::Mode polytope_mode = polytope::Mode::paper;  ///< paper | large (polytope/polytope.hpp)
  /// Sphere-flip radius over the largest point distance. 3.5 measured best on lidar scans (KITTI: 425
  /// against 304 m^3 at 1.5, docs/benchmarks.md); polytope/'s own default of 1.5 suits the synthetic scenes.
  double polytope_radius_factor = 3.5;
  /// The relaxation of each polytope's planes and, with it, its turning and splitting (polytope::Options
  /// relax, turn, split; docs/algorithm.md steps 7b-7d): larger polytopes, every point still verified.
  bool polytope_relax = true;
  bool polytope_turn = true;
  bool polytope_split = true;
  /// A keyframe needs a scan that observed its surroundings (polytope/observation.hpp): at least this many
  /// finite points farther than max(0.05 m, min_point_range) from the sensor, spread over at least this
  /// fraction of the 36 azimuth sectors. Where a scan holds no point the polytope runs out to the box:
  /// space never measured. The defaults suit a 16-beam lidar (a VLP-16 turn gives about 28,000 points);
  /// a forward-looking sensor needs a smaller coverage. Frames that fail the rule are skipped and counted.
  int keyframe_min_points = 1000;
  double keyframe_min_azimuth_coverage = 0.5;

  // Odometry from registration when the sequence has no poses
  /// icp: scan-to-map ICP on a voxel-hash map (mapping/odometry/icp_odometry.hpp, after KISS-ICP);
  /// gicp: PCL registration (method `registration`) onto the last 5 scans at `odometry_voxel_size`.
  OdometryMethod odometry = OdometryMethod::icp;
  RegistrationMethod registration = RegistrationMethod::gicp;  ///< loop verification and odometry: gicp
  double odometry_voxel_size = 0.5;                            ///< m
  double odometry_icp_voxel_size = 1.0;    ///< icp map voxel, m: scans kept and registered at half of it
  int odometry_max_points_per_voxel = 20;  ///< icp map: later points in a full voxel are dropped
  double odometry_max_speed = 50.0;        ///< m/s: a registered motion faster than this is a failed frame
  /// A failed frame (not converged, degenerate, too fast) keeps the constant-velocity prediction and is
  /// reported; this many failed frames in a row end the run (the trajectory is lost).
  int odometry_max_consecutive_failures = 5;

  // Loop closure
  bool loop_closure = true;
  double loop_search_radius = 10.0;  ///< keyframe positions within this distance are candidates, m,
  double loop_drift_fraction =
      0.02;  ///< plus this fraction of the path driven between the two keyframes
             ///< (odometry drift grows with distance); also widens the matching search
  double loop_min_match_score = 0.5;  ///< fraction of grid cells the correlative match must overlap
  int loop_min_keyframe_gap = 30;     ///< skip the most recent keyframes
  int loop_max_candidates = 3;        ///< nearest candidates by position per keyframe
  /// Mean squared correspondence distance accepted, m^2; 0 (the default) leaves it to the inlier gate
  /// below: the mean of squares counts every far pair and sits near any threshold on a good match.
  double loop_max_fitness = 0.0;
  double loop_max_correspondence = 2.0;  ///< registration correspondence distance, m
  /// The gate of a registered loop: of the source points (downsampled), at least loop_min_inlier_ratio
  /// lie within loop_inlier_distance of a target point after alignment, at an RMSE of those inliers of at
  /// most loop_max_inlier_rmse.
  double loop_inlier_distance = 0.5;   ///< m
  double loop_min_inlier_ratio = 0.3;  ///< fraction
  double loop_max_inlier_rmse = 0.33;  ///< m
  int loop_max_verifications = 3;      ///< candidates registered per keyframe, whatever their source
  /// Of those, at most this many without a descriptor match (an exhaustive x, y, yaw search each, the
  /// costly kind); 0 verifies descriptor matches only.
  int loop_max_exhaustive = 1;
  /// After a loop (old O, new C) is accepted, keyframe C + d (d <= this) verifies no candidate within
  /// d + this keyframes of O: the same two stretches, already tied together, so each revisit gets a loop
  /// every this + 1 keyframes instead of one per keyframe (each a registration and a solve); candidates
  /// elsewhere (another revisit) are verified as before. 0 verifies every keyframe.
  int loop_stretch_keyframes = 2;

  // Place recognition (mapping/place/scan_context.hpp): candidates by descriptor as well as by position
  bool loop_descriptor = true;
  int descriptor_rings = 20;
  int descriptor_sectors = 60;
  double descriptor_max_range = 80.0;          ///< m
  double descriptor_sensor_height = 1.73;      ///< sensor above the ground, m (the KITTI car's)
  int loop_descriptor_neighbours = 10;         ///< nearest ring keys compared in full per keyframe
  double loop_descriptor_max_distance = 0.35;  ///< descriptor distance (in [0, 1]) of a match
  /// Half-width of the translation search around a descriptor match (the same place, so near zero), m.
  double loop_descriptor_search_xy = 8.0;
  LoopLoss loop_loss = LoopLoss::cauchy;
  double loop_loss_scale = 1.0;     ///< in whitened error units
  double loop_reject_chi2 = 100.0;  ///< after the robust solve, loops with chi2 above this (10 sigma)
                                    ///< are left out and the graph re-solved; 0 keeps every loop

  // Edge uncertainties (standard deviations) that set the information matrices
  double odometry_sigma_translation = 0.05;  ///< m
  double odometry_sigma_rotation = 0.005;    ///< rad
  /// A given odometry's (`--poses`) scale and yaw drift are calibrated by registering each keyframe's cloud
  /// onto the previous one's (mapping/pipeline/odometry_scale.hpp); the lidar's own odometry is not.
  bool odometry_scale_calibration = true;
  double odometry_scale_max_bias = 0.05;  ///< links measuring a scale outside 1 +- this are not used
  double loop_sigma_translation = 0.1;    ///< m
  double loop_sigma_rotation = 0.01;      ///< rad

  // Solver
  int solver_max_iterations = 50;
  int solver_threads = 1;
  double connectivity_min_depth = 0.05;  ///< overlap depth for an edge between polytopes, m
  /// After a solve, only polytopes that moved more than this since their pairs were last tested (summed
  /// over solves), new and regenerated ones have their pairs tested again; the end of the run tests all.
  double connectivity_update_threshold = 0.01;  ///< m

  /// Throws std::invalid_argument naming the first invalid key and its valid range ("configuration:
  /// exit_margin must be a finite number in [0, 100] m; found inf"). Every key has a closed range
  /// (docs/config.md); NaN and Inf are refused everywhere.
  void validate() const;
};

/// Reads a YAML file. An unreadable file, a syntax error, an unknown or repeated key, a wrong type, a name
/// that is not one of the allowed ones (they are listed) and a value out of its range are errors
/// (std::invalid_argument) that name the file, the line and the key. Keys missing from the file keep
/// their defaults.
MappingConfig load_config(const std::string& path);
/// The configuration as YAML text, one `key: value` line per key (numbers in their shortest exact
/// form: 0.3, not 0.29999999999999999), as the map file keeps it.
std::string to_yaml(const MappingConfig& config);
/// The same keys and values, each preceded by a comment giving its meaning, unit, valid range and
/// default, under section headings: `topomap build --dump-config` and config.yaml beside a map.
/// load_config reads it back to the same configuration.
std::string to_commented_yaml(const MappingConfig& config);

/// One key as config.yaml and docs/config.md describe it.
struct ConfigKeyInfo {
  std::string section;        ///< "Loop closure"
  std::string key;            ///< "loop_search_radius"
  std::string meaning;        ///< one line
  std::string unit;           ///< "m", "points", ...; empty when dimensionless (a ratio, a name, a flag)
  std::string range;          ///< valid values: "[0.1, 1000]", "integer in [1, 100]", "icp, gicp"
  std::string default_value;  ///< as YAML text: "10", "[-10, -10, -1.5]", "icp"
};
/// Every key, in the order of config.yaml.
std::vector<ConfigKeyInfo> config_keys();

}  // namespace topomap::mapping
