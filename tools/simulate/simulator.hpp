#pragma once
/// \file
/// Simulates a complete KITTI-format sequence with ground truth: the one entry point of the simulator.

#include <cstdint>
#include <functional>
#include <string>

#include "tools/simulate/bvh.hpp"
#include "tools/simulate/odometry_drift.hpp"
#include "tools/simulate/world_layout.hpp"

namespace topomap::simulate {

/// `SimulationOptions::trajectory_path` value that selects the built-in loop even when KITTI 00 is present.
inline constexpr const char* kBuiltinTrajectory = "builtin";

/// Largest number of frames, and largest first frame (100000 frames: 2.8 hours at 10 Hz).
inline constexpr std::size_t kMaxFrames = 100000;
/// Surface sample spacing, metres: the smallest gives 16 times the samples of the default 0.2 m (24 M for
/// 500 frames); the largest still samples every obstacle face.
inline constexpr double kMinSurfaceSpacing = 0.05, kMaxSurfaceSpacing = 10.0;
/// Most ray-casting threads.
inline constexpr unsigned kMaxThreads = 256;

/// What to simulate and where to write it.
struct SimulationOptions {
  std::string out_dir;
  std::size_t frames = 500;
  std::size_t first = 0;  ///< first frame taken from the trajectory
  /// KITTI poses file (cam0 frame) or kBuiltinTrajectory; empty: default_trajectory_path() when it exists,
  /// else the built-in loop (with a note saying so).
  std::string trajectory_path;
  std::string lidar = "vlp16";  ///< "vlp16" or "hdl64"
  std::uint64_t seed = 1;
  unsigned threads = 0;                 ///< 0: one per hardware thread
  double surface_spacing = 0.2;         ///< metres between surface samples
  double surface_ground_radius = 30.0;  ///< ground samples within this distance of the path, metres
  WorldOptions world;                   ///< ground_radius is raised to the lidar range + 10 m when smaller
  DriftModel drift;
};

/// What was done, for the console and for benchmarks.
struct SimulationSummary {
  std::string trajectory_source;
  std::size_t frames = 0;
  std::size_t points = 0;         ///< over all scans
  std::size_t triangles = 0;      ///< in the world meshes (the obstacles once, the ground of every pass)
  std::size_t ground_passes = 0;  ///< passes with a ground of their own (ground_passes.hpp)
  /// Pose pairs of the input trajectory in height conflict, those left after the reconciliation, and its
  /// largest height correction in metres (height_reconcile.hpp).
  std::size_t height_conflicts = 0, height_conflicts_left = 0;
  double largest_height_correction_m = 0.0;
  std::size_t objects = 0;
  std::size_t surface_points = 0;
  double path_length = 0.0;  ///< metres driven
  DriftFigures drift;
  unsigned threads = 0;
  double seconds_world = 0.0;  ///< layout, mesh, BVH, surface samples and text files
  double seconds_scans = 0.0;  ///< ray casting and writing the scans
};

/// Console output of a run: `note` for one-off messages, `progress` with (frames done, total) from the
/// calling thread about twice a second and at the end.
struct SimulationCallbacks {
  std::function<void(const std::string&)> note = [](const std::string&) {};
  std::function<void(std::size_t, std::size_t)> progress = [](std::size_t, std::size_t) {};
};

/// The world simulate_sequence lays out along T_world_lidar for these options (its seed, lidar range and
/// world parameters).
World simulated_world(const io::Poses& T_world_lidar, const SimulationOptions& options);

/// The ray-cast mesh of a world as pass `pass` sees it: obstacles and that pass's ground
/// (world.grounds[pass]). Throws std::out_of_range for a pass the world does not have.
Bvh world_mesh(const World& world, std::size_t pass = 0);

/// Writes into options.out_dir (created if needed; old scans there are replaced):
/// velodyne/NNNNNN.bin, calib.txt, times.txt, poses.txt (ground truth, cam0 frame), poses_odometry.txt
/// (drifting odometry, cam0 frame), world.json and world_surface.ply. Deterministic for given options.
/// Throws std::exception with a message naming the file on any failure, and std::invalid_argument before
/// anything is written when an option is out of its range (above), the trajectory file is one the run
/// would overwrite, or out_dir is not a folder.
SimulationSummary simulate_sequence(const SimulationOptions& options,
                                    const SimulationCallbacks& callbacks = {});

}  // namespace topomap::simulate
