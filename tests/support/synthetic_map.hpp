#pragma once
/// \file
/// A hand-made map for tests, benchmarks and demos: keyframes on a serpentine grid, one box-shaped
/// polytope each (box planes, optionally cut by ray planes through keyframe points), edges from overlaps.

#include <Eigen/Core>
#include <cstdint>

#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

struct SyntheticMapOptions {
  int columns = 4;  ///< keyframes per row of the serpentine
  int rows = 1;
  double spacing_m = 8.0;                     ///< between neighbouring keyframes, x and y
  Eigen::Vector3d box_half_m{5.0, 5.0, 1.5};  ///< half extents of each box, keyframe frame
  int ray_planes = 0;                         ///< ray planes through points at ray_radius_m, evenly around z
  double ray_radius_m = 6.0;   ///< below the box's corner distance, so they cut the vertical edges
  int extra_points = 0;        ///< obstacle points per keyframe outside its box, all star vertices
  double drift_yaw_rad = 0.0;  ///< heading error the odometry adds per keyframe (odometry != optimised)
  double min_depth_m = 0.01;   ///< connectivity threshold
  std::uint32_t seed = 1;
};

/// Builds the map with every derived field filled and TopoMap::edges from update_connectivity.
TopoMap make_synthetic_map(const SyntheticMapOptions& options);

}  // namespace topomap::mapping
