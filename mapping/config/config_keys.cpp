// The keys of the configuration: one entry each (kind, range, unit, meaning), in the order of
// config.yaml and docs/config.md. Defaults are MappingConfig's member initialisers
// (mapping/config/config.hpp).
#include "mapping/config/config_table.hpp"

namespace topomap::mapping::config_table {

namespace {
using M = MappingConfig;
constexpr double kLongest = 1000.0;  // metres: no lidar measures farther; larger boxes are typos
const char* const kBoxFace = "below the distance from the sensor to the nearest box face";
const char* const kKeyframes = "Keyframes and polytopes";
const char* const kOdometry = "Odometry by registration (a sequence without poses)";
const char* const kLoops = "Loop closure";
const char* const kPlaces = "Place recognition (Scan Context descriptor)";
const char* const kGraph = "Pose graph and solver";
}  // namespace

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {kKeyframes, "voxel_size", real(&M::voxel_size, 0.01, 10.0, "m"), "keyframe cloud resolution", ""},
      {kKeyframes, "box_min", corner(&M::box_min, -kLongest, 0.0, false, true),
       "polytope bounding box corner around the sensor, lidar frame (x, y, z)", ""},
      {kKeyframes, "box_max", corner(&M::box_max, 0.0, kLongest, true, false),
       "the other corner of the box (the box contains the sensor)", ""},
      {kKeyframes, "exit_margin", real(&M::exit_margin, 0.0, 100.0, "m"),
       "a keyframe when the sensor leaves its polytope shrunk by this (at most half its depth)", ""},
      {kKeyframes, "robot_radius", real(&M::robot_radius, 0.0, 10.0, "m"),
       "every polytope plane at least this far from the sensor", kBoxFace},
      {kKeyframes, "min_point_range", real(&M::min_point_range, 0.0, 100.0, "m"),
       "nearer points are ignored (returns from the vehicle)", kBoxFace},
      {kKeyframes, "max_point_range", real(&M::max_point_range, 0.1, 10000.0, "m"),
       "farther points are not kept in keyframes", "above min_point_range"},
      {kKeyframes, "neighbour_keyframes", integer(&M::neighbour_keyframes, 0, 100, "keyframes"),
       "previous keyframes whose points join a polytope's input", ""},
      {kKeyframes, "polytope_mode", choice(&M::polytope_mode, {polytope::Mode::paper, polytope::Mode::large}),
       "paper: the paper's method plus verify-and-repair; large: paper, then enlarged (docs/algorithm.md)",
       ""},
      {kKeyframes, "polytope_radius_factor", real(&M::polytope_radius_factor, 0.5, 100.0, "", true),
       "sphere-flip radius over the largest point distance", ""},
      {kKeyframes, "polytope_relax", flag(&M::polytope_relax),
       "each plane moved back out to the nearest point no other plane keeps out (docs/algorithm.md, 7b)", ""},
      {kKeyframes, "polytope_turn", flag(&M::polytope_turn),
       "with polytope_relax: planes turned to face the points they alone keep out (7c)", ""},
      {kKeyframes, "polytope_split", flag(&M::polytope_split),
       "with polytope_relax: planes replaced by planes tangent to the polytope's inertia ellipsoid (7d)", ""},
      {kKeyframes, "keyframe_min_points", integer(&M::keyframe_min_points, 0, 10000000, "points"),
       "a keyframe's scan needs this many finite points farther than max(0.05 m, min_point_range) from the "
       "sensor; 0 turns the count off",
       ""},
      {kKeyframes, "keyframe_min_azimuth_coverage", real(&M::keyframe_min_azimuth_coverage, 0.0, 1.0, ""),
       "those points spread over at least this fraction of the 36 azimuth sectors of 10 degrees (lower it "
       "for a "
       "forward-looking sensor)",
       ""},
      {kOdometry, "odometry", choice(&M::odometry, {OdometryMethod::icp, OdometryMethod::gicp}),
       "icp: scan-to-map ICP on a voxel-hash map; gicp: PCL registration (method `registration`) onto the "
       "last 5 scans",
       ""},
      {kOdometry, "registration",
       choice(&M::registration, {RegistrationMethod::gicp, RegistrationMethod::icp}),
       "PCL method of loop verification and of odometry: gicp", ""},
      {kOdometry, "odometry_voxel_size", real(&M::odometry_voxel_size, 0.01, 10.0, "m"),
       "odometry: gicp scan resolution", ""},
      {kOdometry, "odometry_icp_voxel_size", real(&M::odometry_icp_voxel_size, 0.05, 10.0, "m"),
       "odometry: icp map voxel; scans are downsampled to half of it, kept and registered at that", ""},
      {kOdometry, "odometry_max_points_per_voxel",
       integer(&M::odometry_max_points_per_voxel, 1, 1000, "points"),
       "odometry: icp map: later points in a full voxel are dropped", ""},
      {kOdometry, "odometry_max_speed", real(&M::odometry_max_speed, 0.0, 1000.0, "m/s", true),
       "a registered motion faster than this is a failed frame", ""},
      {kOdometry, "odometry_max_consecutive_failures",
       integer(&M::odometry_max_consecutive_failures, 1, 1000000, "frames"),
       "a failed frame keeps the constant-velocity prediction and is reported; more failed frames in a row "
       "end the run",
       ""},
      {kLoops, "loop_closure", flag(&M::loop_closure), "look for loop closures and deform the map", ""},
      {kLoops, "loop_search_radius", real(&M::loop_search_radius, 0.1, kLongest, "m"),
       "keyframes within this distance are loop candidates", ""},
      {kLoops, "loop_drift_fraction", real(&M::loop_drift_fraction, 0.0, 1.0, "", false, true),
       "plus this fraction of the path driven between them (odometry drift grows with distance)", ""},
      {kLoops, "loop_min_match_score", real(&M::loop_min_match_score, 0.0, 1.0, "", true),
       "fraction of grid cells the correlative match must overlap", ""},
      {kLoops, "loop_min_keyframe_gap", integer(&M::loop_min_keyframe_gap, 1, 1000000, "keyframes"),
       "the most recent keyframes are not candidates", ""},
      {kLoops, "loop_max_candidates", integer(&M::loop_max_candidates, 1, 100, "keyframes"),
       "nearest candidates by position per keyframe", ""},
      {kLoops, "loop_max_fitness", real(&M::loop_max_fitness, 0.0, 100.0, "m^2"),
       "mean squared correspondence distance accepted; 0 leaves it to the inlier gate", ""},
      {kLoops, "loop_max_correspondence", real(&M::loop_max_correspondence, 0.0, 100.0, "m", true),
       "registration correspondence distance", ""},
      {kLoops, "loop_inlier_distance", real(&M::loop_inlier_distance, 0.0, 10.0, "m", true),
       "a source point within this of a target point after alignment is an inlier", ""},
      {kLoops, "loop_min_inlier_ratio", real(&M::loop_min_inlier_ratio, 0.0, 1.0, "", true),
       "fraction of the source points (downsampled) that must be inliers", ""},
      {kLoops, "loop_max_inlier_rmse", real(&M::loop_max_inlier_rmse, 0.0, 10.0, "m", true),
       "RMSE of the inliers' distances accepted", ""},
      {kLoops, "loop_max_verifications", integer(&M::loop_max_verifications, 1, 100, "candidates"),
       "candidates registered per keyframe, descriptor matches first", ""},
      {kLoops, "loop_max_exhaustive", integer(&M::loop_max_exhaustive, 0, 100, "candidates"),
       "of those, at most this many without a descriptor match (exhaustive x, y, yaw search); 0: descriptor "
       "matches only",
       ""},
      {kLoops, "loop_stretch_keyframes", integer(&M::loop_stretch_keyframes, 0, 1000, "keyframes"),
       "after a loop, the next this many keyframes verify no candidate on the same old stretch; 0: every "
       "keyframe",
       ""},
      {kPlaces, "loop_descriptor", flag(&M::loop_descriptor),
       "loop candidates from the Scan Context descriptor too", ""},
      {kPlaces, "descriptor_rings", integer(&M::descriptor_rings, 2, 200, "bins"),
       "range bins of the descriptor", ""},
      {kPlaces, "descriptor_sectors", integer(&M::descriptor_sectors, 4, 720, "bins"),
       "azimuth bins of the descriptor", ""},
      {kPlaces, "descriptor_max_range", real(&M::descriptor_max_range, 1.0, kLongest, "m"),
       "points farther from the sensor are left out of the descriptor", ""},
      {kPlaces, "descriptor_sensor_height", real(&M::descriptor_sensor_height, -10.0, 10.0, "m"),
       "sensor above the ground: bins keep z + this, 0 below 0.3 m (the ground)", ""},
      {kPlaces, "loop_descriptor_neighbours", integer(&M::loop_descriptor_neighbours, 1, 1000, "keyframes"),
       "nearest ring keys compared in full per keyframe", ""},
      {kPlaces, "loop_descriptor_max_distance", real(&M::loop_descriptor_max_distance, 0.0, 1.0, ""),
       "descriptor distance (mean column cosine distance) of a match", ""},
      {kPlaces, "loop_descriptor_search_xy", real(&M::loop_descriptor_search_xy, 0.0, 100.0, "m"),
       "half-width of the translation search around a descriptor match", ""},
      {kGraph, "loop_loss", choice(&M::loop_loss, {LoopLoss::cauchy, LoopLoss::huber, LoopLoss::none}),
       "robust loss of loop edges", ""},
      {kGraph, "loop_loss_scale", real(&M::loop_loss_scale, 0.0, 1e6, "", true),
       "scale of the robust loss, in whitened error units", ""},
      {kGraph, "loop_reject_chi2", real(&M::loop_reject_chi2, 0.0, 1e12, ""),
       "loops above this chi2 after the robust solve are left out and the graph re-solved; 0 keeps all", ""},
      {kGraph, "odometry_sigma_translation", real(&M::odometry_sigma_translation, 1e-6, 100.0, "m"),
       "standard deviation of an odometry edge's translation", ""},
      {kGraph, "odometry_sigma_rotation", real(&M::odometry_sigma_rotation, 1e-6, 3.15, "rad"),
       "standard deviation of an odometry edge's rotation", ""},
      {kGraph, "odometry_scale_calibration", flag(&M::odometry_scale_calibration),
       "calibrate a given odometry's scale and yaw drift from keyframe-to-keyframe registrations", ""},
      {kGraph, "odometry_scale_max_bias", real(&M::odometry_scale_max_bias, 0.0, 0.5, ""),
       "keyframe links measuring a scale outside 1 +- this are not used", ""},
      {kGraph, "loop_sigma_translation", real(&M::loop_sigma_translation, 1e-6, 100.0, "m"),
       "standard deviation of a loop edge's translation", ""},
      {kGraph, "loop_sigma_rotation", real(&M::loop_sigma_rotation, 1e-6, 3.15, "rad"),
       "standard deviation of a loop edge's rotation", ""},
      {kGraph, "solver_max_iterations", integer(&M::solver_max_iterations, 1, 10000, "iterations"),
       "iteration cap of each pose-graph solve", ""},
      {kGraph, "solver_threads", integer(&M::solver_threads, 1, 256, "threads"), "threads of the solver", ""},
      {kGraph, "connectivity_min_depth", real(&M::connectivity_min_depth, 0.0, 10.0, "m"),
       "overlap depth for an edge between polytopes", ""},
      {kGraph, "connectivity_update_threshold", real(&M::connectivity_update_threshold, 0.0, 10.0, "m"),
       "after a solve, only polytopes moved more than this (or new) have their overlaps tested again; the "
       "end of the run tests all",
       ""},
  };
  return table;
}

}  // namespace topomap::mapping::config_table
