#pragma once
/// \file
/// The area of a polytope face loop (the halfspace intersection's volume sums its pyramids).

#include <Eigen/Geometry>

#include "polytope/polytope.hpp"

namespace topomap::polytope {

/// The area (square metres) of a face loop ordered counter-clockwise seen from the side its plane's unit
/// normal `n` points to (negative for the other order); `centre` is any point, nearby for accuracy.
double loop_area_m2(const Eigen::Vector3d& n, const Eigen::Vector3d& centre,
                    const std::vector<Eigen::Vector3d>& vertices, const std::vector<int>& face);

}  // namespace topomap::polytope
