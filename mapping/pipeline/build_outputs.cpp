#include "mapping/pipeline/build_outputs.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/cloud_file.hpp"
#include "io/trajectory_file.hpp"
#include "mapping/config/config.hpp"
#include "mapping/geometry/union_volume.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/pipeline/build_folder.hpp"
#include "mapping/pipeline/evaluation.hpp"
#include "mapping/pipeline/evaluation_trajectory.hpp"
#include "mapping/pipeline/kitti_drift.hpp"

namespace fs = std::filesystem;

namespace topomap::mapping {

std::vector<std::string> BuildOutputs::all() const {
  std::vector<std::string> out = {map, config, metrics};
  out.insert(out.end(), trajectories.begin(), trajectories.end());
  out.push_back(manifest);
  return out;
}

std::vector<std::string> BuildOutputs::names() const {
  std::vector<std::string> out;
  for (const std::string& path : all()) out.push_back(fs::path(path).filename().string());
  return out;
}

BuildOutputs output_paths(const std::string& folder) {
  const fs::path f(folder);
  BuildOutputs out;
  out.folder = folder;
  out.map = (f / ("map" + std::string(kMapFileExtension))).string();
  out.config = (f / "config.yaml").string();
  out.metrics = (f / "metrics.json").string();
  out.manifest = (f / "manifest.json").string();
  for (const char* poses : {"odometry", "optimized"})
    for (const char* format : {"kitti", "tum"})
      out.trajectories.push_back((f / ("trajectory_" + std::string(poses) + "_" + format + ".txt")).string());
  return out;
}

void prepare_output_folder(const BuildOutputs& outputs) {
  std::error_code error;
  if (fs::exists(outputs.folder, error) && !fs::is_directory(outputs.folder, error))
    throw std::invalid_argument("--out " + outputs.folder + " exists and is not a folder");
  fs::create_directories(outputs.folder, error);
  if (error) throw std::invalid_argument("--out " + outputs.folder + ": cannot create: " + error.message());
  if (::access(outputs.folder.c_str(), W_OK | X_OK) != 0)
    throw std::invalid_argument("--out " + outputs.folder + ": cannot write there: " + std::strerror(errno));
  for (const std::string& path : outputs.all()) {
    const fs::file_status status = fs::status(path, error);
    if (fs::exists(status) && !fs::is_regular_file(status)) {
      throw std::invalid_argument(path + " exists and is not a regular file (" +
                                  (fs::is_directory(status) ? "a directory" : "a special file") +
                                  "): the output cannot replace it; remove it or choose another --out");
    }
  }
}

namespace {}  // namespace

void write_outputs(const BuildOutputs& outputs, const TopoMap& map, const FrameRun& run,
                   const std::optional<io::Calibration>& calibration, const nlohmann::json& metrics,
                   const std::string& config_yaml) {
  std::vector<io::FileContents> files{{outputs.map, encode_map(map)}, {outputs.config, config_yaml}};
  const io::Poses optimised = frame_poses(map, run.frames, run.T_odom, PoseSet::optimised, run.odometry_scale,
                                          run.odometry_yaw_per_m);
  const io::Poses* poses[] = {&run.T_odom, &optimised};
  for (std::size_t k = 0; k < 2; ++k) {
    // KITTI files are camera-frame poses, so that they compare directly with KITTI ground truth.
    files.push_back(
        {outputs.trajectories[2 * k],
         io::kitti_poses_text(calibration ? io::lidar_to_camera_poses(*poses[k], calibration->T_cam0_velo)
                                          : *poses[k])});
    files.push_back({outputs.trajectories[2 * k + 1], io::tum_trajectory_text(run.times, *poses[k])});
  }
  files.push_back({outputs.metrics, metrics.dump(2) + "\n"});
  files.push_back({outputs.manifest, manifest_text(outputs.names())});  // renamed last: it lists the others
  io::write_files_atomically(files);
}

nlohmann::json run_metrics(const TopoMap& map, const MappingStats& stats, const FrameRun& run,
                           const OdometryStats* odometry, const io::Poses* truth) {
  nlohmann::json metrics;
  metrics["frames"] = run.frames.size();
  metrics["keyframes"] = map.keyframes.size();
  metrics["polytopes"] = map.polytopes.size();
  metrics["loops"] = stats.loops_accepted;
  metrics["loops_rejected"] = stats.loops_rejected;
  metrics["loops_rejected_by_solve"] = stats.loops_rejected_by_solve;
  metrics["edges"] = map.edges.size();
  metrics["seconds"] = run.seconds;
  metrics["unreadable_frames"] = run.unreadable;
  metrics["frames_out_of_memory"] = run.out_of_memory;
  metrics["frames_unobserved"] = run.unobserved;
  metrics["keyframes_unobserved"] = stats.keyframes_unobserved;
  metrics["dropped_nonfinite_points"] = run.dropped_nonfinite;
  metrics["frames_per_second"] = static_cast<double>(run.frames.size()) / std::max(run.seconds, 1e-9);
  metrics["cpu_seconds"] = run.cpu_seconds;
  metrics["frames_per_cpu_second"] = static_cast<double>(run.frames.size()) / std::max(run.cpu_seconds, 1e-9);
  metrics["polytope_seconds"] = stats.polytope_seconds;
  metrics["solve_seconds"] = stats.solve_seconds;
  metrics["registration_seconds"] = stats.registration_seconds;
  metrics["odometry_scale"] = stats.odometry_scale;
  metrics["odometry_yaw_per_m"] = stats.odometry_yaw_per_m;
  metrics["odometry_scale_links"] = stats.scale_links;
  metrics["odometry_scale_links_used"] = stats.scale_links_used;
  metrics["odometry_scale_seconds"] = stats.scale_seconds;
  metrics["polytope_failures"] = stats.polytope_failures;
  metrics["deformation_points_inside"] = stats.deformation_points_inside;
  metrics["deformation_polytopes_unbuilt"] = stats.deformation_polytopes_unbuilt;
  metrics["polytopes_repaired"] = stats.polytopes_repaired;
  metrics["connectivity_pairs_tested"] = stats.connectivity_pairs_tested;
  metrics["skipped"] = stats.skipped;
  metrics["interrupted"] = run.interrupted;
  double volume = 0.0;
  for (const auto& p : map.polytopes) volume += p.volume_m3;
  metrics["total_volume_m3"] = volume;
  metrics["union_volume_m3"] = union_volume(map.polytopes).volume_m3;  // overlaps counted once
  if (odometry && odometry->frames > 0)
    for (const auto& m : odometry_metrics(*odometry)) {
      if (m.count)
        metrics[m.key] = static_cast<std::size_t>(m.value);
      else
        metrics[m.key] = m.value;
    }
  if (truth) {
    io::Poses true_poses;
    for (const std::size_t f : run.frames) true_poses.push_back(truth->at(f));
    const KittiDrift drift = kitti_drift(true_poses, run.T_odom);
    if (drift.segments > 0) {
      metrics["drift_translation_percent"] = drift.translation_percent;
      metrics["drift_rotation_deg_per_m"] = drift.rotation_deg_per_m;
    }
  }
  return metrics;
}

bool add_ground_truth_metrics(nlohmann::json& metrics, const TopoMap& map, const io::KittiSequence& truth,
                              const std::string& sequence_dir, const StopRequested& stop) {
  const auto stop_requested = [&stop] { return stop && stop(); };
  const io::Poses& gt = truth.lidar_poses();
  const fs::path surface_path = fs::path(sequence_dir) / "world_surface.ply";
  if (!fs::exists(surface_path)) return true;
  if (stop_requested()) return false;
  const std::vector<Eigen::Vector3d> surface = io::read_cloud(surface_path.string()).points;
  constexpr double kDepth = 0.1;  // metres, as the issue defines the metric
  // Each count is abandoned at the next polytope once a signal came; the figures are then left out.
  if (stop_requested()) return false;
  const auto before = points_inside(placed_by_odometry(map), gt, surface, kDepth, stop);
  if (!before || stop_requested()) return false;
  const auto after = points_inside(map, gt, surface, kDepth, stop);
  if (!after || stop_requested()) return false;
  const auto true_poses = points_inside(placed_by_truth(map, gt), gt, surface, kDepth, stop);
  if (!true_poses) return false;
  metrics["gt_points_inside_before"] = *before;
  metrics["gt_points_inside_after"] = *after;
  metrics["gt_points_inside_true_poses"] = *true_poses;
  metrics["gt_surface_points"] = surface.size();
  return true;
}

}  // namespace topomap::mapping
