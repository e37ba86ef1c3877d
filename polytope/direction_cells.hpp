#pragma once
/// \file
/// A cube map of directions: cheap buckets for points seen from the origin.

#include <Eigen/Core>
#include <algorithm>

namespace topomap::polytope {

/// Cell of direction x (x != 0) in a cube map with g x g cells on each of the 6 cube faces: 0 .. 6g^2-1.
inline int cube_cell(const Eigen::Vector3d& x, int g) {
  const Eigen::Vector3d a = x.cwiseAbs();
  // Arithmetic, not branches: for points in random directions a branch here mispredicts every other time.
  const int x_dominant = static_cast<int>(a.x() >= a.y()) & static_cast<int>(a.x() >= a.z());
  const int axis = (1 - x_dominant) * (2 - (a.y() >= a.z()));
  const double inv = 1.0 / a[axis];
  const double s = x[(axis + 1) % 3] * inv, t = x[(axis + 2) % 3] * inv;
  const int i = std::clamp(static_cast<int>((s + 1.0) * 0.5 * g), 0, g - 1);
  const int j = std::clamp(static_cast<int>((t + 1.0) * 0.5 * g), 0, g - 1);
  const int face = 2 * axis + (x[axis] > 0.0 ? 1 : 0);
  return (face * g + i) * g + j;
}

}  // namespace topomap::polytope
