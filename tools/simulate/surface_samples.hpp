#pragma once
/// \file
/// Ground truth for evaluation: the world's surface as labelled points at a stated spacing.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/kitti_files.hpp"
#include "tools/simulate/world.hpp"

namespace topomap::simulate {

/// Labelled points on the world's surface, world frame, metres.
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;
  std::vector<SurfaceLabel> labels;
  double spacing = 0.0;        ///< no point of a sampled surface is farther than about this from a sample
  double ground_radius = 0.0;  ///< ground is sampled only within this distance of the path
};

/// Samples every obstacle face on a grid of at most `spacing` metres (parts buried under every pass's ground
/// or inside a tree's crown are left out) and the ground on an x-y grid of `spacing` within `ground_radius`
/// of the sensor positions of T_world_lidar. Where the passes' grounds overlap, only the lowest is sampled:
/// a pass's free space lies above its own ground, which may be above another pass's ground but never below.
SurfaceSamples sample_surface(const World& world, const io::Poses& T_world_lidar, double spacing,
                              double ground_radius);

/// Writes the samples as binary little-endian PLY: float x, y, z and uchar label per vertex; the spacing,
/// the frame and the label names are stated in the header's comments. Throws naming the file on failure.
void write_surface_ply(const std::string& path, const SurfaceSamples& samples);

}  // namespace topomap::simulate
