#pragma once
/// \file
/// The KITTI odometry benchmark's drift metric (as its devkit defines it): for segments starting every
/// 10 frames with lengths 100, 200, ..., 800 m along the true path, the error of the estimated relative
/// motion over the segment, translation as a percentage of the length and rotation per metre, averaged
/// over every segment that fits.

#include <cstddef>

#include "io/kitti_files.hpp"

namespace topomap::mapping {

struct KittiDrift {
  double translation_percent = 0.0;  ///< mean translation error over segment length, %
  double rotation_deg_per_m = 0.0;   ///< mean rotation error over segment length, deg/m
  std::size_t segments = 0;          ///< 0: the path is shorter than 100 m, the figures mean nothing
};

/// `truth` and `estimate` are poses of the same frames, in order (any world frames: only relative
/// motions are compared). Throws std::invalid_argument when their lengths differ.
KittiDrift kitti_drift(const io::Poses& truth, const io::Poses& estimate);

}  // namespace topomap::mapping
