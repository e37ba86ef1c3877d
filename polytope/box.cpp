#include "polytope/box.hpp"

#include <algorithm>

namespace topomap::polytope {

std::vector<Eigen::Vector3d> box_surface_points(const Box& box, int samples) {
  const int n = std::max(0, samples) + 2;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const bool on_surface = i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1;
        if (!on_surface) continue;
        const Eigen::Vector3d t(i / double(n - 1), j / double(n - 1), k / double(n - 1));
        points.push_back(box.min + t.cwiseProduct(box.max - box.min));
      }
  return points;
}

Plane box_plane(const Box& box, const Eigen::Vector3d& query, int face) {
  const int axis = face / 2;
  const bool upper = face % 2 == 1;
  Plane plane;
  plane.n = Eigen::Vector3d::Zero();
  plane.n[axis] = upper ? 1.0 : -1.0;
  plane.offset = upper ? box.max[axis] - query[axis] : query[axis] - box.min[axis];
  plane.source.kind = PlaneSource::Kind::box;
  plane.source.box_face = face;
  return plane;
}

double depth_in_box(const Box& box, const Eigen::Vector3d& query) {
  return std::min((query - box.min).minCoeff(), (box.max - query).minCoeff());
}

}  // namespace topomap::polytope
