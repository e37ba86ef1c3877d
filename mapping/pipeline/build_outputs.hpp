#pragma once
/// \file
/// The outputs of `topomap build` (and of build_sequence): their paths, the checks made on them before any
/// frame is read, and writing them, each atomically (a failure names the file and leaves the previous one
/// byte-identical). Internal (not installed): it speaks nlohmann::json.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/kitti_sequence.hpp"
#include "mapping/pipeline/evaluation.hpp"
#include "mapping/pipeline/map_builder.hpp"

namespace topomap::mapping {

/// Every file `topomap build --out FOLDER` writes.
struct BuildOutputs {
  std::string folder, map, config, metrics;
  std::vector<std::string> trajectories;   ///< odometry, optimized: KITTI then TUM
  std::string manifest;                    ///< manifest.json: the names of all of them (mapping/build_folder)
  std::vector<std::string> all() const;    ///< every path above but the folder
  std::vector<std::string> names() const;  ///< their file names
};

BuildOutputs output_paths(const std::string& folder);

/// Before any frame is read: the folder exists (created) and is a folder, and no output path is
/// something other than a regular file (a directory named metrics.json would fail the last write of a
/// long run). Throws std::invalid_argument naming the path.
void prepare_output_folder(const BuildOutputs& outputs);

/// The counters of a run as metrics.json holds them (docs/formats.md, "metrics.json").
/// With `odometry` (a run that estimated its odometry): odometry_seconds, odometry_frames_per_second,
/// odometry_failures. With `truth` (lidar poses by sequence position): drift_translation_percent and
/// drift_rotation_deg_per_m of the run's odometry poses (KITTI metric), when the path is long enough.
nlohmann::json run_metrics(const TopoMap& map, const MappingStats& stats, const FrameRun& run,
                           const OdometryStats* odometry = nullptr, const io::Poses* truth = nullptr);

/// Adds the surface ground-truth figures (gt_points_inside_*; the trajectory's are in
/// evaluation_metrics.hpp) for `truth`, reading world_surface.ply from
/// `sequence_dir` when present. Returns false when `stop` answered true (the figures are then left out).
bool add_ground_truth_metrics(nlohmann::json& metrics, const TopoMap& map, const io::KittiSequence& truth,
                              const std::string& sequence_dir, const StopRequested& stop);

/// Writes the map, config.yaml (`config_yaml`: the commented form, mapping::to_commented_yaml), the four
/// trajectories, metrics.json and manifest.json as one group
/// (io::write_files_atomically): all of them are made in memory and flushed to temporaries first, so a
/// failure changes none of the previous outputs and a signal cannot leave the new map beside old metrics.
/// Throws io::IoError naming the file.
void write_outputs(const BuildOutputs& outputs, const TopoMap& map, const FrameRun& run,
                   const std::optional<io::Calibration>& calibration, const nlohmann::json& metrics,
                   const std::string& config_yaml);

}  // namespace topomap::mapping
