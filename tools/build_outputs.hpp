#pragma once
/// \file
/// The outputs of `topomap build`: their paths, the checks made on them before any frame is read, and
/// writing them, each atomically (a failure names the file and leaves the previous one byte-identical).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/kitti_sequence.hpp"
#include "mapping/keyframe_manager.hpp"
#include "tools/build_frames.hpp"

namespace topomap::tools {

/// Every file `topomap build --out FOLDER` writes.
struct BuildOutputs {
  std::string folder, map, config, metrics;
  std::vector<std::string> trajectories;  ///< odometry, optimized: KITTI then TUM
  std::vector<std::string> all() const;
};

BuildOutputs output_paths(const std::string& folder);

/// Before any frame is read: the folder exists (created) and is a folder, and no output path is
/// something other than a regular file (a directory named metrics.json would fail the last write of a
/// long run). Throws std::invalid_argument naming the path.
void prepare_output_folder(const BuildOutputs& outputs);

/// Writes the map, config.yaml and the four trajectories. Throws (io::IoError naming the file) on failure.
void write_map_and_trajectories(const BuildOutputs& outputs, const mapping::TopoMap& map, const FrameRun& run,
                                const std::optional<io::Calibration>& calibration);

/// The counters of a run as metrics.json holds them (docs/formats.md, "metrics.json").
/// With `odometry` (a run that estimated its odometry): odometry_seconds, odometry_frames_per_second,
/// odometry_failures. With `truth` (lidar poses by sequence position): drift_translation_percent and
/// drift_rotation_deg_per_m of the run's odometry poses (KITTI metric), when the path is long enough.
nlohmann::json run_metrics(const mapping::TopoMap& map, const mapping::MappingStats& stats,
                           const FrameRun& run, const mapping::OdometryStats* odometry = nullptr,
                           const io::Poses* truth = nullptr);

/// Adds the ground-truth figures (ate_*, gt_points_inside_*) for `truth`, reading world_surface.ply from
/// `sequence_dir` when present. Returns false when a signal stopped it (the figures are then left out).
bool add_ground_truth_metrics(nlohmann::json& metrics, const mapping::TopoMap& map,
                              const io::KittiSequence& truth, const std::string& sequence_dir);

/// Writes metrics.json atomically.
void write_metrics(const BuildOutputs& outputs, const nlohmann::json& metrics);

}  // namespace topomap::tools
