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
  // Arithmetic, not branches: for points in random directions a branch here mispredicts every other time.
  // The components are loaded by index from x itself (already in memory), not from a copy on the stack.
  const int x_dominant = static_cast<int>(ax >= ay) & static_cast<int>(ax >= az);
  const int axis = (1 - x_dominant) * (2 - static_cast<int>(ay >= az));
  static constexpr int kNext[3] = {1, 2, 0}, kAfter[3] = {2, 0, 1};
  const double* c = x.data();
  const double inv = 1.0 / std::abs(c[axis]);
  const double s = c[kNext[axis]] * inv, t = c[kAfter[axis]] * inv;
  const int i = std::clamp(static_cast<int>((s + 1.0) * 0.5 * g), 0, g - 1);
  const int j = std::clamp(static_cast<int>((t + 1.0) * 0.5 * g), 0, g - 1);
  const int face = 2 * axis + (c[axis] > 0.0 ? 1 : 0);
  return (face * g + i) * g + j;
}

}  // namespace topomap::polytope
