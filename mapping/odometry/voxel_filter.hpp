#pragma once
/// \file
/// Voxel downsampling that keeps real measured points (not centroids), deterministically.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace topomap::mapping {

/// Keeps, per voxel of edge `voxel_size` (metres), the point nearest the voxel centre, and drops points
/// whose distance to the origin is outside [min_range, max_range]. The output order is the order of
/// first appearance, so the same input gives the same output. Kept points are real points: a polytope
/// that is free of them is free of measured points, not of averages.
/// When `represented` is given, it receives for each kept point how many input points (within range) its
/// voxel held.
std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points, double voxel_size,
                                              double min_range = 0.0, double max_range = 1e12,
                                              std::vector<std::size_t>* represented = nullptr);

}  // namespace topomap::mapping
