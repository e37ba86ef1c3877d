#include "tools/simulate/simulator.hpp"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/kitti_files.hpp"
#include "tools/simulate/bvh.hpp"
#include "tools/simulate/height_reconcile.hpp"
#include "tools/simulate/lidar.hpp"
#include "tools/simulate/scan_writer.hpp"
#include "tools/simulate/surface_samples.hpp"
#include "tools/simulate/trajectory.hpp"
#include "tools/simulate/world_json.hpp"

namespace topomap::simulate {

namespace {

namespace fs = std::filesystem;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The files of out_dir a run replaces (the scans aside).
const char* const kOutputFiles[] = {"calib.txt",          "times.txt",  "poses.txt",
                                    "poses_odometry.txt", "world.json", "world_surface.ply"};

/// Every check that needs no file read, made before anything is written; messages name the option.
void check_options(const SimulationOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("no output folder given (--out)");
  const auto count = [](const char* option, std::size_t value, std::size_t low) {
    if (value < low || value > kMaxFrames) {
      throw std::invalid_argument(std::string(option) + " is " + std::to_string(value) + "; expected " +
                                  std::to_string(low) + " to " + std::to_string(kMaxFrames) + " frames");
    }
  };
  count("--frames", options.frames, 1);
  count("--first", options.first, 0);
  if (options.threads > kMaxThreads) {
    throw std::invalid_argument("--threads is " + std::to_string(options.threads) + "; expected 0 to " +
                                std::to_string(kMaxThreads));
  }
  if (!(options.surface_spacing >= kMinSurfaceSpacing && options.surface_spacing <= kMaxSurfaceSpacing)) {
    std::ostringstream message;
    message << "--surface-spacing is " << options.surface_spacing << " m; expected " << kMinSurfaceSpacing
            << " to " << kMaxSurfaceSpacing << " m";
    throw std::invalid_argument(message.str());
  }
  std::error_code error;
  if (fs::exists(options.out_dir, error) && !fs::is_directory(options.out_dir, error)) {
    throw std::invalid_argument("--out " + options.out_dir + " exists and is not a folder");
  }
  const std::string& trajectory = options.trajectory_path;
  if (trajectory.empty() || trajectory == kBuiltinTrajectory) return;
  io::require_regular_file(trajectory, "trajectory (--trajectory)");
  std::vector<io::NamedPath> outputs;
  for (const char* name : kOutputFiles)
    outputs.push_back({std::string("--out folder's ") + name, (fs::path(options.out_dir) / name).string()});
  io::require_distinct_paths({{"--trajectory", trajectory}}, outputs);
}

io::Poses load_trajectory(const SimulationOptions& options, const io::Calibration& calib,
                          const SimulationCallbacks& callbacks, std::string& source) {
  std::string path = options.trajectory_path;
  const bool builtin = path == kBuiltinTrajectory;
  if (path.empty()) path = default_trajectory_path();
  if (!builtin && !path.empty()) {
    source = path;
    return kitti_trajectory(path, calib.T_cam0_velo, options.first, options.frames);
  }
  source = "built-in loop";
  if (!builtin) {
    callbacks.note("no KITTI poses file found (looked for " + std::string(TOPOMAP_SIMULATE_SHARED_DIR) +
                   "/data/kitti/poses/00.txt and beside the executable); using the built-in closed loop");
  }
  const io::Poses loop = builtin_loop_trajectory(options.first + options.frames);
  const Eigen::Isometry3d T_first_inv = loop[options.first].inverse();
  io::Poses out;
  for (std::size_t i = options.first; i < loop.size(); ++i) out.push_back(T_first_inv * loop[i]);
  return out;
}

void write_text_files(const std::string& dir, const io::Calibration& calib, const io::Poses& truth,
                      const io::Poses& odometry) {
  io::write_kitti_calib((fs::path(dir) / "calib.txt").string(), calib);
  std::vector<double> times(truth.size());
  for (std::size_t i = 0; i < times.size(); ++i) times[i] = 0.1 * static_cast<double>(i);
  io::write_kitti_times((fs::path(dir) / "times.txt").string(), times);
  io::write_kitti_poses((fs::path(dir) / "poses.txt").string(),
                        io::lidar_to_camera_poses(truth, calib.T_cam0_velo));
  io::write_kitti_poses((fs::path(dir) / "poses_odometry.txt").string(),
                        io::lidar_to_camera_poses(odometry, calib.T_cam0_velo));
}

}  // namespace

World simulated_world(const io::Poses& T_world_lidar, const SimulationOptions& options) {
  WorldOptions world_options = options.world;
  world_options.ground_radius =
      std::max(world_options.ground_radius, LidarModel::by_name(options.lidar).max_range + 10.0);
  return layout_world(T_world_lidar, world_options, options.seed);
}

Bvh world_mesh(const World& world, std::size_t pass) {
  std::vector<Patch> patches = obstacle_patches(world);
  const std::vector<Patch> ground = ground_patches(world.grounds.at(pass));
  patches.insert(patches.end(), ground.begin(), ground.end());
  return Bvh(triangulate(patches));
}

SimulationSummary simulate_sequence(const SimulationOptions& options, const SimulationCallbacks& callbacks) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  const LidarModel lidar = LidarModel::by_name(options.lidar);
  const io::Calibration calib = kitti00_calibration();
  SimulationSummary summary;
  // One world under the whole path: KITTI's heights reconciled where it comes back at another height.
  const HeightReconciliation heights =
      reconcile_heights(load_trajectory(options, calib, callbacks, summary.trajectory_source),
                        ground_pass_options(options.world));
  const io::Poses& truth = heights.T_world_lidar;
  summary.height_conflicts = heights.conflicts;
  summary.height_conflicts_left = heights.conflicts_left;
  summary.largest_height_correction_m = heights.largest_correction_m;
  summary.frames = truth.size();
  summary.path_length = distance_along(truth).back();

  const World world = simulated_world(truth, options);
  summary.objects = world.boxes.size() + world.poles.size() + world.trees.size();
  // One mesh per pass: the obstacles with that pass's ground (a pass's frames see only their own ground).
  std::vector<Bvh> meshes;
  const std::size_t obstacle_triangles = triangulate(obstacle_patches(world)).size();
  summary.triangles = obstacle_triangles;
  for (std::size_t p = 0; p < world.grounds.size(); ++p) {
    meshes.push_back(world_mesh(world, p));
    summary.triangles += meshes.back().size() - obstacle_triangles;
  }
  summary.ground_passes = world.grounds.size();

  fs::create_directories(fs::path(options.out_dir) / "velodyne");
  const io::Poses odometry = simulate_odometry(truth, options.drift, options.seed);
  summary.drift = kitti_drift(truth, odometry);
  write_text_files(options.out_dir, calib, truth, odometry);
  const SurfaceSamples surface =
      sample_surface(world, truth, options.surface_spacing, options.surface_ground_radius);
  summary.surface_points = surface.points.size();
  write_surface_ply((fs::path(options.out_dir) / "world_surface.ply").string(), surface);

  SequenceDescription description{options.seed,
                                  summary.trajectory_source,
                                  options.first,
                                  truth.size(),
                                  options.world.sensor_height,
                                  lidar,
                                  "world_surface.ply",
                                  surface.spacing,
                                  surface.ground_radius,
                                  surface.points.size(),
                                  options.drift,
                                  summary.drift};
  write_world_json((fs::path(options.out_dir) / "world.json").string(), world, description);
  summary.seconds_world = seconds_since(start);

  const auto scans_start = std::chrono::steady_clock::now();
  std::vector<const Bvh*> mesh_pointers;
  for (const Bvh& mesh : meshes) mesh_pointers.push_back(&mesh);
  ScanWriter writer(mesh_pointers, world.ground_of_pose, lidar, options.seed, options.out_dir);
  remove_scans_from(options.out_dir, truth.size());
  const ScanTotals totals = writer.write_all(truth, options.threads, callbacks.progress);
  summary.points = totals.points;
  summary.threads = totals.threads;
  summary.seconds_scans = seconds_since(scans_start);
  return summary;
}

}  // namespace topomap::simulate
