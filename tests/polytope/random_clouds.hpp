#pragma once
/// \file
/// Random test clouds of varied size and shape, reproducible from a seed.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "polytope/polytope.hpp"

namespace topomap::polytope::testing {

struct RandomCase {
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d query = Eigen::Vector3d::Zero();
  Options options;
  std::string shape;         ///< which generator made it, for failure messages
  bool query_clear = false;  ///< false: no query far enough from the points was found
};

/// Case number `seed`: a box of random size and position, a shape among uniform, shell, planes, line,
/// duplicates, integer grid (exact zero coordinates), half-space, clusters and empty; a query at least
/// 5 cm from every point and inside the box by more than the margin.
RandomCase random_case(unsigned seed);

/// 20,000 points (fixed seed) on the floor (z = -1) and ceiling (z = 1) of a 12 x 12 m room about the origin,
/// its four walls, and a pillar of radius 0.2 m at (2, 0.5) from floor to ceiling: the case of the relaxation
/// and the turning (a pillar's foot raises the floor; planes tilted between the pillar and the floor).
std::vector<Eigen::Vector3d> pillar_room();

}  // namespace topomap::polytope::testing
