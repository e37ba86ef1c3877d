#pragma once
/// \file
/// Trajectories in the formats evaluation tools read: KITTI (3x4 per line) and TUM
/// (`time tx ty tz qx qy qz qw`).

#include <string>
#include <vector>

#include "io/kitti_files.hpp"

namespace topomap::io {

/// The TUM text of `poses` at `times`: `time tx ty tz qx qy qz qw` a line (TUM RGB-D format; evo and rpg
/// tools read it). Throws std::invalid_argument when the counts differ.
std::string tum_trajectory_text(const std::vector<double>& times, const Poses& poses);

/// Writes tum_trajectory_text atomically; throws IoError naming the file.
void write_tum_trajectory(const std::string& path, const std::vector<double>& times, const Poses& poses);

/// Reads a TUM trajectory; throws IoError naming the line for a line without 8 finite numbers, a zero
/// quaternion or a translation beyond 1e7 m.
Poses read_tum_trajectory(const std::string& path, std::vector<double>* times = nullptr);

}  // namespace topomap::io
