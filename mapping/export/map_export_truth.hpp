#pragma once
/// \file
/// The ground truth the pictures of a map compare with (`topomap export --ground-truth`, the top view's
/// ground-truth line and `--plot-trajectory`): a KITTI poses file given by the user, or the poses.txt of
/// the sequence the map was built from (TopoMap::source) when that folder is still there.

#include <optional>
#include <string>

#include "io/kitti_files.hpp"
#include "mapping/geometry/map_geometry.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

struct GroundTruth {
  io::Poses T_world_lidar;  ///< lidar poses indexed by frame position (Keyframe::frame_index)
  std::string file;         ///< the poses file read
  std::string note;         ///< how the file was read (converted with calib.txt, or taken as lidar poses)
};

/// `path` non-empty (given as `option`): that KITTI poses file, converted from camera (cam0) to lidar
/// poses with the calib.txt of the map's source sequence when that sequence is present (as `topomap build`
/// reads its poses), otherwise taken as lidar poses (said in `note`). `path` empty: the source
/// sequence's poses.txt when present, else nullopt with the reason in `why_none`.
/// Throws io::IoError naming the file for an unreadable or malformed file, and when it has fewer poses
/// than the map's last keyframe needs.
std::optional<GroundTruth> find_ground_truth(const TopoMap& map, const std::string& path,
                                             const std::string& option, std::string& why_none);

/// T_map_truth: the truth frame placed in the map's world under `poses` by matching the first keyframe
/// (as ate_rmse and metrics.json's ATE do). Identity for a map without keyframes.
Eigen::Isometry3d truth_in_map(const TopoMap& map, const GroundTruth& truth, PoseSet poses);

}  // namespace topomap::mapping
