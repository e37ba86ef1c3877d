#pragma once
/// \file
/// The bounding box as planes and as virtual obstacle points on its surface.

#include <Eigen/Core>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Points on the box surface, input frame: a (samples+2)^3 grid's outer layer (the corners when
/// samples = 0). They go through the sphere flip with the real points, so the box bounds every direction.
std::vector<Eigen::Vector3d> box_surface_points(const Box& box, int samples);

/// Face f (0..5 = -x,+x,-y,+y,-z,+z) as a plane in the query frame.
Plane box_plane(const Box& box, const Eigen::Vector3d& query, int face);

/// Distance from the query to the nearest box face, metres (negative when outside).
double depth_in_box(const Box& box, const Eigen::Vector3d& query);

}  // namespace topomap::polytope
