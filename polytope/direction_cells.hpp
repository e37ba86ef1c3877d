#pragma once
/// \file
/// A cube map of directions: cheap buckets for points seen from the origin.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace topomap::polytope {

/// Cell of direction x (x != 0) in a cube map with g x g cells on each of the 6 cube faces: 0 .. 6g^2-1.
/// Face 2a (-) or 2a+1 (+) holds the directions whose largest |component| is on axis a; within it, the
/// cell's row and column come from the next two components (cyclically) over that largest one.
inline int cube_cell(const Eigen::Vector3d& x, int g) {
  const double ax = std::abs(x.x()), ay = std::abs(x.y()), az = std::abs(x.z());
  // Selections by the axis, which GCC compiles partly to branches. Measured both ways (bench_polytope,
  // alternating builds): on lidar scans, whose points come in firing order, they predict, and the star
  // cells' selection of a KITTI crop takes half the time of the index form (loading the components by a
  // computed index); on the random-order synthetic scenes the index form is 15-30 % faster. Topomap's
  // clouds are scans, so the selections stay.
  const bool on_x = ax >= ay && ax >= az;
  const bool on_y = !on_x && ay >= az;
  const double largest = on_x ? ax : on_y ? ay : az;
  const double along = on_x ? x.x() : on_y ? x.y() : x.z();
  const double first = on_x ? x.y() : on_y ? x.z() : x.x();
  const double second = on_x ? x.z() : on_y ? x.x() : x.y();
  const int axis = on_x ? 0 : on_y ? 1 : 2;
  const double inv = 1.0 / largest;
  const int i = std::clamp(static_cast<int>((first * inv + 1.0) * 0.5 * g), 0, g - 1);
  const int j = std::clamp(static_cast<int>((second * inv + 1.0) * 0.5 * g), 0, g - 1);
  const int face = 2 * axis + (along > 0.0 ? 1 : 0);
  return (face * g + i) * g + j;
}

}  // namespace topomap::polytope
