#include "polytope/sphere_flip.hpp"

namespace topomap::polytope {

void sphere_flip(const std::vector<Eigen::Vector3d>& points_local, double radius,
                 std::vector<Eigen::Vector3d>& flipped) {
  flipped.resize(points_local.size());
  const double two_r = 2.0 * radius;
  for (std::size_t i = 0; i < points_local.size(); ++i) {
    const double norm = points_local[i].norm();
    flipped[i] = points_local[i] * ((two_r - norm) / norm);
  }
}

Eigen::Vector3d sphere_unflip(const Eigen::Vector3d& flipped, double radius) {
  const double norm = flipped.norm();
  return flipped * (norm / (2.0 * radius - norm));
}

}  // namespace topomap::polytope
