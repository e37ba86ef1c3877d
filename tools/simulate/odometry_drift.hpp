#pragma once
/// \file
/// What an odometry would have estimated for a ground-truth trajectory: the relative motions with a scale
/// bias, a heading bias and white noise, chained up (so errors accumulate with distance as real drift does).

#include <cstdint>
#include <vector>

#include "io/kitti_files.hpp"

namespace topomap::simulate {

/// Error model per step between consecutive frames; `d` is the step's length in metres. The biases are
/// drawn once per seed: magnitude in [0.7, 1.3] times the value given, random sign.
struct DriftModel {
  double scale_bias = 0.01;          ///< fraction of distance (1 %)
  double yaw_bias = 5.0e-5;          ///< rad per metre driven (0.0029 deg/m)
  double translation_noise = 0.003;  ///< per-axis std. dev. per step, fraction of d
  double yaw_noise = 1.5e-4;         ///< std. dev. per step, rad * sqrt(d / 1 m)
  double tilt_noise = 3e-5;          ///< roll and pitch std. dev. per step, rad * sqrt(d / 1 m)
};

/// Odometry poses T_world_lidar (world = the first pose, which is kept exact) for the ground truth.
/// Deterministic for a given seed.
io::Poses simulate_odometry(const io::Poses& T_world_lidar_truth, const DriftModel& model,
                            std::uint64_t seed);

/// The KITTI odometry benchmark's drift figures: over all segments starting every 10 frames with lengths
/// 100, 200, ..., 800 m (those that fit; half the path when none does), the mean relative translation error
/// (percent of segment length) and rotation error (deg per metre).
struct DriftFigures {
  double translation_percent = 0.0;
  double rotation_deg_per_m = 0.0;
  std::size_t segments = 0;
};
DriftFigures kitti_drift(const io::Poses& T_world_lidar_truth, const io::Poses& T_world_lidar_estimate);

}  // namespace topomap::simulate
