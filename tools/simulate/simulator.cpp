#include "tools/simulate/simulator.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "io/kitti_files.hpp"
#include "tools/simulate/bvh.hpp"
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

io::Poses load_trajectory(const SimulationOptions& options, const io::Calibration& calib,
                          const SimulationCallbacks& callbacks, std::string& source) {
  if (options.frames == 0) throw std::invalid_argument("--frames must be at least 1");
  std::string path = options.trajectory_path;
  const bool builtin = path == kBuiltinTrajectory;
  if (!builtin && !path.empty() && !fs::is_regular_file(path)) {
    throw std::runtime_error(path + ": trajectory file not found");
  }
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

Bvh world_mesh(const World& world) {
  std::vector<Patch> patches = obstacle_patches(world);
  const std::vector<Patch> ground = ground_patches(world.ground);
  patches.insert(patches.end(), ground.begin(), ground.end());
  return Bvh(triangulate(patches));
}

SimulationSummary simulate_sequence(const SimulationOptions& options, const SimulationCallbacks& callbacks) {
  const auto start = std::chrono::steady_clock::now();
  if (options.out_dir.empty()) throw std::invalid_argument("no output folder given (--out)");
  const LidarModel lidar = LidarModel::by_name(options.lidar);
  const io::Calibration calib = kitti00_calibration();
  SimulationSummary summary;
  const io::Poses truth = load_trajectory(options, calib, callbacks, summary.trajectory_source);
  summary.frames = truth.size();
  summary.path_length = distance_along(truth).back();

  const World world = simulated_world(truth, options);
  summary.objects = world.boxes.size() + world.poles.size() + world.trees.size();
  const Bvh mesh = world_mesh(world);
  summary.triangles = mesh.size();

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
  ScanWriter writer(mesh, lidar, options.seed, options.out_dir);
  remove_scans_from(options.out_dir, truth.size());
  const ScanTotals totals = writer.write_all(truth, options.threads, callbacks.progress);
  summary.points = totals.points;
  summary.threads = totals.threads;
  summary.seconds_scans = seconds_since(scans_start);
  return summary;
}

}  // namespace topomap::simulate
