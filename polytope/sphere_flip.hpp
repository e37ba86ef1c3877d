#pragma once
/// \file
/// Sphere flipping about the query: p' = p (2R - |p|) / |p|, query frame.

#include <Eigen/Core>
#include <vector>

namespace topomap::polytope {

/// Flips `points_local` (query frame, none at the origin) into `flipped`; R must exceed max|p| / 2 so
/// that every image keeps the direction of its point (the caller picks R from the data).
void sphere_flip(const std::vector<Eigen::Vector3d>& points_local, double radius,
                 std::vector<Eigen::Vector3d>& flipped);

/// Inverse map: p = p' |p'| / (2R - |p'|).
Eigen::Vector3d sphere_unflip(const Eigen::Vector3d& flipped, double radius);

}  // namespace topomap::polytope
