#include <algorithm>
#include <cmath>

#include "polytope/direction_cells.hpp"
#include "polytope/face_geometry.hpp"

namespace topomap::polytope {

bool Polytope::contains(const Eigen::Vector3d& x, double tolerance) const {
  for (Eigen::Index i = 0; i < b.size(); ++i)
    if (A.row(i).dot(x) > b[i] + tolerance) return false;
  return true;
}

std::size_t Polytope::count_strictly_inside(const std::vector<Eigen::Vector3d>& points,
                                            double tolerance) const {
  // Directions from the interior point: about twice as many cells as planes, up to 6 x 128 x 128.
  const int cells = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(b.size()) / 3.0)), 4, 128);
  std::vector<Eigen::Index> last(static_cast<std::size_t>(6 * cells * cells), 0);
  std::size_t inside = 0;
  for (const Eigen::Vector3d& x : points) {
    if (!x.allFinite()) continue;
    const Eigen::Vector3d d = x - interior_point;
    const int cell = d.squaredNorm() > 0.0 ? cube_cell(d, cells) : 0;
    Eigen::Index& k0 = last[static_cast<std::size_t>(cell)];
    if (b.size() > 0 && A.row(k0).dot(x) - b[k0] >= -tolerance) continue;
    bool strictly = true;
    for (Eigen::Index k = 0; k < b.size() && strictly; ++k)
      if (A.row(k).dot(x) - b[k] >= -tolerance) strictly = false, k0 = k;
    inside += strictly ? 1 : 0;
  }
  return inside;
}

Eigen::Vector3d Polytope::position(const PointRef& ref, const std::vector<Eigen::Vector3d>& input) const {
  return ref.kind == PointRef::Kind::box ? box_points.at(ref.index) : input.at(ref.index);
}

double loop_area_m2(const Eigen::Vector3d& n, const Eigen::Vector3d& centre,
                    const std::vector<Eigen::Vector3d>& vertices, const std::vector<int>& face) {
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < face.size(); ++k)
    area_vector += (vertices[static_cast<std::size_t>(face[k])] - centre)
                       .cross(vertices[static_cast<std::size_t>(face[(k + 1) % face.size()])] - centre);
  return 0.5 * n.dot(area_vector);
}

}  // namespace topomap::polytope
