#pragma once
/// \file
/// world.json: the analytic description of a simulated sequence's world, sensor and odometry error.

#include <cstdint>
#include <string>

#include "tools/simulate/lidar.hpp"
#include "tools/simulate/odometry_drift.hpp"
#include "tools/simulate/world.hpp"

namespace topomap::simulate {

/// What, besides the world itself, world.json records.
struct SequenceDescription {
  std::uint64_t seed = 0;
  std::string trajectory_source;  ///< the poses file, or "built-in loop"
  std::size_t first_frame = 0;
  std::size_t frames = 0;
  double sensor_height = 0.0;
  LidarModel lidar;
  std::string surface_file;
  double surface_spacing = 0.0;
  double surface_ground_radius = 0.0;
  std::size_t surface_points = 0;
  DriftModel drift;
  DriftFigures drift_figures;
};

/// Writes the description as JSON (world frame, metres, radians). Objects are listed with their exact
/// parameters; the ground as its heightfield (vertex heights row by row, present cells as '0'/'1' strings).
void write_world_json(const std::string& path, const World& world, const SequenceDescription& description);

}  // namespace topomap::simulate
