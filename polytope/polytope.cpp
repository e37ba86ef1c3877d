#include <algorithm>
#include <cmath>

#include "polytope/direction_cells.hpp"
#include "polytope/face_geometry.hpp"

namespace topomap::polytope {

namespace {
/// A number in [0, 4) that increases with the angle of (x, y) from the +x axis, as atan2 does: sorting by it
/// orders the same way at a fraction of the cost.
double pseudo_angle(double y, double x) {
  const double l1 = std::abs(x) + std::abs(y);
  if (!(l1 > 0.0)) return 0.0;
  if (y >= 0.0) return x >= 0.0 ? y / l1 : 1.0 - x / l1;
  return x < 0.0 ? 2.0 - y / l1 : 3.0 + x / l1;
}
}  // namespace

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

double order_face_loop(const Eigen::Vector3d& n, const std::vector<Eigen::Vector3d>& vertices,
                       std::vector<int>& face) {
  if (face.size() < 3) return 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int v : face) centroid += vertices[v];
  centroid /= static_cast<double>(face.size());
  const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u);
  thread_local std::vector<std::pair<double, int>> by_angle;
  by_angle.clear();
  for (int v : face) {
    const Eigen::Vector3d r = vertices[v] - centroid;
    by_angle.emplace_back(pseudo_angle(w.dot(r), u.dot(r)), v);
  }
  std::sort(by_angle.begin(), by_angle.end());
  for (std::size_t k = 0; k < by_angle.size(); ++k) face[k] = by_angle[k].second;
  return loop_area_m2(n, centroid, vertices, face);
}

double loop_area_m2(const Eigen::Vector3d& n, const Eigen::Vector3d& centre,
                    const std::vector<Eigen::Vector3d>& vertices, const std::vector<int>& face) {
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < face.size(); ++k)
    area_vector += (vertices[static_cast<std::size_t>(face[k])] - centre)
                       .cross(vertices[static_cast<std::size_t>(face[(k + 1) % face.size()])] - centre);
  return 0.5 * n.dot(area_vector);
}

void volume_of_ordered_faces(Polytope& polytope, const Eigen::Vector3d& inside) {
  polytope.volume_m3 = 0.0;
  for (Eigen::Index i = 0; i < polytope.b.size(); ++i) {
    const Eigen::Vector3d n = polytope.A.row(i).transpose();
    const double area =
        loop_area_m2(n, inside, polytope.vertices, polytope.faces[static_cast<std::size_t>(i)]);
    polytope.volume_m3 += area * (polytope.b[i] - n.dot(inside)) / 3.0;
  }
}

void order_faces_and_volume(Polytope& polytope, const Eigen::Vector3d& inside) {
  polytope.faces.resize(static_cast<std::size_t>(polytope.b.size()));
  polytope.volume_m3 = 0.0;
  for (Eigen::Index i = 0; i < polytope.b.size(); ++i) {
    const Eigen::Vector3d n = polytope.A.row(i).transpose();
    const double area = order_face_loop(n, polytope.vertices, polytope.faces[static_cast<std::size_t>(i)]);
    polytope.volume_m3 += area * (polytope.b[i] - n.dot(inside)) / 3.0;
  }
}

}  // namespace topomap::polytope
