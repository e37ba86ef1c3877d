#include "mapping/export/map_export_truth.hpp"

#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/kitti_sequence.hpp"

namespace topomap::mapping {

namespace fs = std::filesystem;

namespace {

/// The map's source is a KITTI sequence folder that is still here.
bool source_present(const TopoMap& map) {
  std::error_code error;
  return !map.source.empty() && fs::is_directory(fs::path(map.source) / "velodyne", error);
}

void require_every_keyframe(const TopoMap& map, const GroundTruth& truth) {
  for (const Keyframe& k : map.keyframes) {
    if (k.frame_index >= truth.T_world_lidar.size()) {
      throw io::IoError(truth.file, "has " + std::to_string(truth.T_world_lidar.size()) +
                                        " poses, but keyframe " + std::to_string(k.id) +
                                        " of the map was made from frame " + std::to_string(k.frame_index) +
                                        " (0-based): not the ground truth of this map's sequence");
    }
  }
}

}  // namespace

std::optional<GroundTruth> find_ground_truth(const TopoMap& map, const std::string& path,
                                             const std::string& option, std::string& why_none) {
  GroundTruth truth;
  if (!path.empty()) {
    io::require_regular_file(path, option);
    truth.file = path;
    if (source_present(map)) {
      io::SequenceOptions options;
      options.poses_path = path;
      const io::KittiSequence sequence(map.source, options);
      truth.T_world_lidar = sequence.lidar_poses();
      truth.note = sequence.calibration() ? "camera poses converted to lidar poses with " +
                                                (fs::path(map.source) / "calib.txt").string()
                                          : "no calib.txt in " + map.source + ": taken as lidar poses";
    } else {
      truth.T_world_lidar = io::read_kitti_poses(path);
      truth.note = "the map's sequence (" + (map.source.empty() ? std::string("unnamed") : map.source) +
                   ") is not here to give its calib.txt: taken as lidar poses";
    }
  } else {
    const fs::path poses = fs::path(map.source) / "poses.txt";
    std::error_code error;
    if (!source_present(map) || !fs::exists(poses, error)) {
      why_none = map.source.empty() || !source_present(map)
                     ? "the map's sequence (" + (map.source.empty() ? std::string("unnamed") : map.source) +
                           ") is not here"
                     : "the map's sequence " + map.source + " has no poses.txt";
      return std::nullopt;
    }
    const io::KittiSequence sequence(map.source);
    truth.file = poses.string();
    truth.T_world_lidar = sequence.lidar_poses();
    truth.note = sequence.calibration() ? "the sequence's poses.txt, converted to lidar poses with calib.txt"
                                        : "the sequence's poses.txt (no calib.txt: taken as lidar poses)";
  }
  require_every_keyframe(map, truth);
  return truth;
}

Eigen::Isometry3d truth_in_map(const TopoMap& map, const GroundTruth& truth, PoseSet poses) {
  if (map.keyframes.empty()) return Eigen::Isometry3d::Identity();
  const Keyframe& first = map.keyframes.front();
  return keyframe_pose(first, poses) * truth.T_world_lidar.at(first.frame_index).inverse();
}

}  // namespace topomap::mapping
