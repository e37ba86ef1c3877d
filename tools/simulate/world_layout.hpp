#pragma once
/// \file
/// Lays out a procedural street world along a trajectory: ground under the whole neighbourhood, rows of box
/// buildings set back from the road, parked cars, poles and trees on the verges, nothing on the road.

#include <cstdint>

#include "io/kitti_files.hpp"
#include "tools/simulate/ground_passes.hpp"
#include "tools/simulate/world.hpp"

namespace topomap::simulate {

/// Parameters of the layout; lengths in metres.
struct WorldOptions {
  double sensor_height = 1.73;      ///< lidar above the ground, as on the KITTI car
  double ground_radius = 110.0;     ///< ground exists within this distance of the path
  double ground_cell = 2.0;         ///< heightfield cell edge
  double ground_smoothing = 2.0;    ///< std. deviation of the height smoothing at the path (grows away)
  double extension = 60.0;          ///< the path is extended straight on by this much at both ends
  double building_clearance = 8.0;  ///< no building closer to any point of the path
  double verge_clearance = 3.0;     ///< no pole, tree or car closer to the path
  double object_gap = 0.5;          ///< minimum gap between two objects' footprints
};

/// The ground passes' options (sensor height, ground radius, cell, smoothing) of a world laid out with
/// `options`; the conflict rule at its defaults.
GroundPassOptions ground_pass_options(const WorldOptions& options);

/// The world for the trajectory T_world_lidar (poses in the world frame). The same poses, options and seed
/// always give the same world.
World layout_world(const io::Poses& T_world_lidar, const WorldOptions& options, std::uint64_t seed);

}  // namespace topomap::simulate
