#pragma once
/// \file
/// Ground-truth figures of a run's trajectory: position RMSE over every frame (not only keyframes) and the
/// truth of every loop closure. Truth: lidar poses indexed by frame position in the sequence, metres.

#include <utility>
#include <vector>

#include "io/kitti_files.hpp"
#include "mapping/geometry/map_geometry.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// The pose of every processed frame: with PoseSet::odometry its odometry pose `T_odom[i]`; with
/// PoseSet::optimised that pose re-anchored on the optimised pose of the last keyframe at or before it,
/// T_world_keyframe * C(T_world_keyframe_odometry^-1 * T_odom[i]), where C multiplies the translation by
/// `odometry_scale` and turns the rotation by `odometry_yaw_per_m` rad a metre of the motion (the given
/// odometry's calibration, FrameRun; mapping/pipeline/odometry_scale.hpp) (frames before the first
/// keyframe keep their odometry pose). `frames` (ascending) and `T_odom` have one entry per frame.
io::Poses frame_poses(const TopoMap& map, const std::vector<std::size_t>& frames, const io::Poses& T_odom,
                      PoseSet which, double odometry_scale = 1.0, double odometry_yaw_per_m = 0.0);

/// RMSE of the positions `estimate[i]` of frames `frames[i]` against `truth`, metres, after expressing the
/// estimate in the truth's frame by matching the first frame's pose. Throws std::out_of_range when the
/// truth has no pose for a frame, std::invalid_argument when the sizes differ.
double ate_frames_rmse(const std::vector<std::size_t>& frames, const io::Poses& estimate,
                       const io::Poses& truth);

/// One loop closure (old keyframe, new keyframe) against the truth.
struct LoopTruth {
  KeyframeId old_keyframe = 0, new_keyframe = 0;
  std::size_t old_frame = 0, new_frame = 0;
  double true_distance_m = 0.0;  ///< between the two frames' true positions
  /// Relative-pose error after optimisation: (T_true_old^-1 T_true_new)^-1 (T_old^-1 T_new) with the
  /// keyframes' optimised poses; its translation (metres) and rotation angle (degrees).
  double error_m = 0.0, error_deg = 0.0;
  /// The translation error's horizontal and vertical parts (the old keyframe's true frame, z up):
  /// where a ground truth disagrees with itself in height between two passes (KITTI 00, 08) and the
  /// simulator's ground follows each pass, the scans cannot see that height, so it shows in error_z_m.
  double error_xy_m = 0.0, error_z_m = 0.0;
};

/// The truth of every loop of `loops` (keyframe ids of `map`). Throws std::out_of_range for a keyframe
/// the map or a frame the truth does not have.
std::vector<LoopTruth> loop_truth(const TopoMap& map,
                                  const std::vector<std::pair<KeyframeId, KeyframeId>>& loops,
                                  const io::Poses& truth);

}  // namespace topomap::mapping
