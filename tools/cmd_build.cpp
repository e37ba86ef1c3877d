// `topomap build SEQUENCE_DIR --out OUT_DIR`: replays a KITTI-format sequence and builds the map.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "io/kitti_sequence.hpp"
#include "io/trajectory_file.hpp"
#include "mapping/config.hpp"
#include "mapping/evaluation.hpp"
#include "mapping/keyframe_manager.hpp"
#include "mapping/map_file.hpp"
#include "mapping/scan_odometry.hpp"
#include "tools/command_registry.hpp"
#include "tools/progress.hpp"

namespace fs = std::filesystem;

namespace topomap::tools {
namespace {

struct BuildOptions {
  std::string sequence, out, poses, config;
  std::size_t first = 0, last = std::numeric_limits<std::size_t>::max();
  bool quiet = false;
};

std::atomic<bool> g_interrupted{false};
void on_signal(int) {
  g_interrupted = true;
}

/// Per-frame poses after optimisation: each frame follows the correction of the last keyframe before it.
io::Poses corrected_frame_poses(const mapping::TopoMap& map, const std::vector<std::size_t>& frames,
                                const io::Poses& T_odom) {
  io::Poses out;
  std::size_t k = 0;
  Eigen::Isometry3d T_world_odom = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    while (k < map.keyframes.size() && map.keyframes[k].frame_index <= frames[i]) {
      T_world_odom = map.keyframes[k].T_world_keyframe * map.keyframes[k].T_world_keyframe_odometry.inverse();
      ++k;
    }
    out.push_back(T_world_odom * T_odom[i]);
  }
  return out;
}

void write_trajectory(const std::string& stem, const std::vector<double>& times, const io::Poses& poses,
                      const std::optional<io::Calibration>& calib) {
  io::write_tum_trajectory(stem + "_tum.txt", times, poses);
  // KITTI files are camera-frame poses, so that they compare directly with KITTI ground truth.
  io::write_kitti_poses(stem + "_kitti.txt",
                        calib ? io::lidar_to_camera_poses(poses, calib->T_cam0_velo) : poses);
}

int run(const BuildOptions& opt) {
  const mapping::MappingConfig config =
      opt.config.empty() ? mapping::MappingConfig() : mapping::load_config(opt.config);
  io::SequenceOptions seq_options;
  seq_options.poses_path = opt.poses;
  const io::KittiSequence sequence(opt.sequence, seq_options);
  for (const auto& note : sequence.notes()) std::cerr << "note: " << note << "\n";
  // With --poses, the sequence's own poses.txt (if any) is the ground truth.
  std::optional<io::KittiSequence> truth;
  if (!opt.poses.empty() && fs::exists(fs::path(opt.sequence) / "poses.txt")) truth.emplace(opt.sequence);
  if (!sequence.has_poses())
    std::cerr << "note: no poses: odometry from " << config.registration << " registration\n";

  const std::size_t first = std::min(opt.first, sequence.size());
  const std::size_t last = std::min(opt.last, sequence.size() - 1);
  if (first > last) throw std::invalid_argument("--first " + std::to_string(first) + " is after --last");
  fs::create_directories(opt.out);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::vector<std::string> events;
  mapping::KeyframeManager manager(config, [&](const std::string& line) {
    events.push_back(line);
    if (!opt.quiet) std::cerr << "\n" << line << "\n";
  });
  mapping::ScanOdometry scan_odometry(config);
  std::vector<std::size_t> frames;
  std::vector<double> times;
  io::Poses T_odom;
  Progress progress(last - first + 1, opt.quiet);
  std::size_t unreadable = 0;
  std::size_t i = first;  // after the loop: the first frame not looked at
  for (; i <= last && !g_interrupted; ++i) {
    io::Frame frame;
    try {
      frame = sequence.read(i);
    } catch (const io::IoError& e) {
      // One bad scan in a long sequence costs that frame, not the run: counted and reported.
      ++unreadable;
      std::cerr << "\nskipped frame: " << e.what() << "\n";
      continue;
    }
    const Eigen::Isometry3d T =
        frame.T_world_lidar ? *frame.T_world_lidar : scan_odometry.add(frame.cloud.points);
    manager.add_frame(i, frame.time, frame.cloud.points, T);
    frames.push_back(i);
    times.push_back(frame.time);
    T_odom.push_back(T);
    const auto& map = manager.map();
    progress.update(i - first + 1, map.keyframes.size(), map.polytopes.size(),
                    manager.stats().loops_accepted);
  }
  manager.finish();
  progress.done();
  const double seconds = progress.seconds();
  // Interrupted means frames were left: a signal after the last frame (while writing, say) changes nothing,
  // and the exit code, the console and metrics.json agree on it.
  const bool interrupted = i <= last;
  if (frames.empty() && interrupted) {  // stopped before the first frame: the previous map stays
    std::cerr << "interrupted before the first frame: no map written\n";
    return 130;
  }
  if (frames.empty()) throw std::runtime_error("no frame of " + opt.sequence + " could be read");
  if (interrupted)
    std::cerr << "interrupted: writing the map of the " << frames.size() << " frames processed\n";

  mapping::TopoMap& map = manager.map();
  map.source = fs::absolute(opt.sequence).string();
  map.configuration_yaml = mapping::to_yaml(config);
  const std::string map_path =
      (fs::path(opt.out) / ("map" + std::string(mapping::kMapFileExtension))).string();
  mapping::save_map(map_path, map);
  std::ofstream(fs::path(opt.out) / "config.yaml") << map.configuration_yaml;
  write_trajectory((fs::path(opt.out) / "trajectory_odometry").string(), times, T_odom,
                   sequence.calibration());
  write_trajectory((fs::path(opt.out) / "trajectory_optimized").string(), times,
                   corrected_frame_poses(map, frames, T_odom), sequence.calibration());

  const mapping::MappingStats& stats = manager.stats();
  nlohmann::json metrics;
  metrics["frames"] = frames.size();
  metrics["keyframes"] = map.keyframes.size();
  metrics["polytopes"] = map.polytopes.size();
  metrics["loops"] = stats.loops_accepted;
  metrics["loops_rejected"] = stats.loops_rejected;
  metrics["loops_rejected_by_solve"] = stats.loops_rejected_by_solve;
  metrics["edges"] = map.edges.size();
  metrics["seconds"] = seconds;
  metrics["unreadable_frames"] = unreadable;
  metrics["frames_per_second"] = static_cast<double>(frames.size()) / std::max(seconds, 1e-9);
  metrics["polytope_seconds"] = stats.polytope_seconds;
  metrics["solve_seconds"] = stats.solve_seconds;
  metrics["registration_seconds"] = stats.registration_seconds;
  metrics["polytope_failures"] = stats.polytope_failures;
  metrics["deformation_points_inside"] = stats.deformation_points_inside;
  metrics["polytopes_repaired"] = stats.polytopes_repaired;
  metrics["skipped"] = stats.skipped;
  metrics["interrupted"] = interrupted;
  double volume = 0.0;
  for (const auto& p : map.polytopes) volume += p.volume_m3;
  metrics["total_volume_m3"] = volume;
  if (truth && truth->has_poses()) {
    const io::Poses& gt = truth->lidar_poses();
    metrics["ate_odometry_m"] = mapping::ate_rmse(map, gt, mapping::PoseSet::odometry);
    metrics["ate_optimized_m"] = mapping::ate_rmse(map, gt, mapping::PoseSet::optimised);
    const fs::path surface_path = fs::path(opt.sequence) / "world_surface.ply";
    if (fs::exists(surface_path)) {
      const std::vector<Eigen::Vector3d> surface = io::read_cloud(surface_path.string()).points;
      constexpr double kDepth = 0.1;  // metres, as the issue defines the metric
      metrics["gt_points_inside_before"] =
          mapping::points_inside(mapping::placed_by_odometry(map), gt, surface, kDepth);
      metrics["gt_points_inside_after"] = mapping::points_inside(map, gt, surface, kDepth);
      metrics["gt_points_inside_true_poses"] =
          mapping::points_inside(mapping::placed_by_truth(map, gt), gt, surface, kDepth);
      metrics["gt_surface_points"] = surface.size();
    }
  }
  std::ofstream(fs::path(opt.out) / "metrics.json") << metrics.dump(2) << "\n";
  std::cout << "frames " << frames.size() << ", keyframes " << map.keyframes.size() << ", polytopes "
            << map.polytopes.size() << ", loops " << stats.loops_accepted << ", edges " << map.edges.size()
            << ", " << seconds << " s\n";
  for (const char* key :
       {"ate_odometry_m", "ate_optimized_m", "gt_points_inside_before", "gt_points_inside_after"}) {
    if (metrics.contains(key)) std::cout << key << " " << metrics[key] << "\n";
  }
  std::cout << "wrote " << map_path << ", trajectories, config.yaml and metrics.json in " << opt.out << "\n";
  return interrupted ? 130 : 0;
}

const bool registered = register_command(
    {"build", "replay a KITTI-format sequence and build the deformable topological map", 20,
     [](CLI::App& sub) {
       auto opt = std::make_shared<BuildOptions>();
       sub.add_option("sequence", opt->sequence, "KITTI-format sequence folder (velodyne/, poses.txt, ...)")
           ->required()
           ->check(CLI::ExistingDirectory);
       sub.add_option("--out", opt->out, "output folder")->required();
       sub.add_option("--poses", opt->poses, "KITTI-format poses file to use as odometry (cam0 frame)")
           ->check(CLI::ExistingFile);
       sub.add_option("--config", opt->config, "YAML configuration (see config.yaml in an output folder)")
           ->check(CLI::ExistingFile);
       sub.add_option("--first", opt->first, "first frame (position in the sequence, 0-based)");
       sub.add_option("--last", opt->last, "last frame, inclusive");
       sub.add_flag("--quiet", opt->quiet, "no progress line");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
}  // namespace topomap::tools
