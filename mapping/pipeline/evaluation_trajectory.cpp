#include "mapping/pipeline/evaluation_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mapping/pipeline/odometry_scale.hpp"

namespace topomap::mapping {

namespace {

const Eigen::Isometry3d& truth_at(const io::Poses& truth, std::size_t frame) {
  if (frame >= truth.size()) {
    throw std::out_of_range("evaluation: frame " + std::to_string(frame) + " but the ground truth has " +
                            std::to_string(truth.size()) + " poses");
  }
  return truth[frame];
}

}  // namespace

io::Poses frame_poses(const TopoMap& map, const std::vector<std::size_t>& frames, const io::Poses& T_odom,
                      PoseSet which, double odometry_scale, double odometry_yaw_per_m) {
  if (frames.size() != T_odom.size())
    throw std::invalid_argument("frame_poses: " + std::to_string(frames.size()) + " frames but " +
                                std::to_string(T_odom.size()) + " odometry poses");
  if (which == PoseSet::odometry) return T_odom;
  io::Poses out;
  out.reserve(frames.size());
  std::size_t k = 0;
  const Keyframe* last = nullptr;  // the last keyframe at or before the frame
  for (std::size_t i = 0; i < frames.size(); ++i) {
    while (k < map.keyframes.size() && map.keyframes[k].frame_index <= frames[i]) last = &map.keyframes[k++];
    if (!last) {
      out.push_back(T_odom[i]);
    } else if (odometry_scale == 1.0 && odometry_yaw_per_m == 0.0) {
      out.push_back(last->T_world_keyframe * last->T_world_keyframe_odometry.inverse() * T_odom[i]);
    } else {
      out.push_back(last->T_world_keyframe *
                    calibrated_motion(last->T_world_keyframe_odometry.inverse() * T_odom[i], odometry_scale,
                                      odometry_yaw_per_m));
    }
  }
  return out;
}

double ate_frames_rmse(const std::vector<std::size_t>& frames, const io::Poses& estimate,
                       const io::Poses& truth) {
  if (frames.size() != estimate.size())
    throw std::invalid_argument("ate_frames_rmse: " + std::to_string(frames.size()) + " frames but " +
                                std::to_string(estimate.size()) + " poses");
  if (frames.empty()) return 0.0;
  const Eigen::Isometry3d T_truth_estimate = truth_at(truth, frames.front()) * estimate.front().inverse();
  double sum = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i)
    sum += ((T_truth_estimate * estimate[i]).translation() - truth_at(truth, frames[i]).translation())
               .squaredNorm();
  return std::sqrt(sum / static_cast<double>(frames.size()));
}

std::vector<LoopTruth> loop_truth(const TopoMap& map,
                                  const std::vector<std::pair<KeyframeId, KeyframeId>>& loops,
                                  const io::Poses& truth) {
  constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
  std::vector<LoopTruth> out;
  for (const auto& [old_id, new_id] : loops) {
    if (old_id >= map.keyframes.size() || new_id >= map.keyframes.size())
      throw std::out_of_range("loop_truth: loop " + std::to_string(old_id) + " -> " + std::to_string(new_id) +
                              " but the map has " + std::to_string(map.keyframes.size()) + " keyframes");
    const Keyframe& a = map.keyframes[old_id];
    const Keyframe& b = map.keyframes[new_id];
    LoopTruth loop;
    loop.old_keyframe = old_id;
    loop.new_keyframe = new_id;
    loop.old_frame = a.frame_index;
    loop.new_frame = b.frame_index;
    const Eigen::Isometry3d& Ta = truth_at(truth, a.frame_index);
    const Eigen::Isometry3d& Tb = truth_at(truth, b.frame_index);
    loop.true_distance_m = (Tb.translation() - Ta.translation()).norm();
    const Eigen::Isometry3d error =
        (Ta.inverse() * Tb).inverse() * (a.T_world_keyframe.inverse() * b.T_world_keyframe);
    loop.error_m = error.translation().norm();
    // The error in the old keyframe's true frame (error is in the new keyframe's estimated frame).
    const Eigen::Vector3d error_old = (Ta.inverse() * Tb).linear() * error.translation();
    loop.error_xy_m = error_old.head<2>().norm();
    loop.error_z_m = std::abs(error_old.z());
    loop.error_deg = Eigen::AngleAxisd(error.rotation()).angle() * kDegPerRad;
    out.push_back(loop);
  }
  return out;
}

}  // namespace topomap::mapping
