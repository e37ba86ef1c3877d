#include "polytope/verify_repair.hpp"

#include "polytope/direction_cells.hpp"

#include <algorithm>
#include <limits>

namespace topomap::polytope {

namespace {
/// max_i (n_i.p - offset_i) and its plane: >= -tolerance means p is not strictly inside.
std::pair<double, int> outermost(const Planes& planes, const Eigen::Vector3d& p) {
  double best = -std::numeric_limits<double>::infinity();
  int arg = -1;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const double s = planes[i].signed_distance(p);
    if (s > best) best = s, arg = static_cast<int>(i);
  }
  return {best, arg};
}
}  // namespace

void find_violators(const Planes& planes, const std::vector<Eigen::Vector3d>& points_local, std::size_t count,
                    double tolerance, std::vector<int>& violators) {
  violators.clear();
  const int m = static_cast<int>(planes.size());
  if (m == 0) {
    for (std::size_t j = 0; j < count; ++j) violators.push_back(static_cast<int>(j));
    return;
  }
  // Points in similar directions from the query are usually cut off by the same plane: remember it per cell.
  constexpr int kCells = 8;
  int cached[6 * kCells * kCells] = {};
  for (std::size_t j = 0; j < count; ++j) {
    const Eigen::Vector3d& p = points_local[j];
    const int cell = cube_cell(p, kCells);
    if (planes[cached[cell]].signed_distance(p) >= -tolerance) continue;
    int found = -1;
    for (int i = 0; i < m; ++i)
      if (planes[i].signed_distance(p) >= -tolerance) {
        found = i;
        break;
      }
    if (found >= 0)
      cached[cell] = found;
    else
      violators.push_back(static_cast<int>(j));
  }
}

int repair(Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
           const std::vector<PointRef>& refs, const std::vector<int>& violators, double margin,
           double tolerance) {
  std::vector<std::pair<double, int>> order;
  for (int j : violators) order.emplace_back(-outermost(planes, points_local[j]).first, j);
  std::sort(order.begin(), order.end());
  int added = 0;
  for (const auto& [depth, j] : order) {
    const Eigen::Vector3d& p = points_local[j];
    const auto [distance, nearest] = outermost(planes, p);
    if (distance >= -tolerance) continue;  // already cut off by an added plane
    Plane plane;
    const Plane& near = planes[nearest];
    const double shifted = near.n.dot(p);
    if (shifted >= margin + tolerance && near.source.kind != PlaneSource::Kind::ray) {
      plane.n = near.n;
      plane.offset = shifted;
      plane.source = near.source;
      if (near.source.kind == PlaneSource::Kind::box) plane.source.kind = PlaneSource::Kind::axis;
    } else {
      plane.n = p.normalized();
      plane.offset = p.norm();
      plane.source.kind = PlaneSource::Kind::ray;
    }
    plane.source.offset_ref = refs[j];
    plane.source.offset_at_margin = false;
    planes.push_back(plane);
    ++added;
  }
  return added;
}

}  // namespace topomap::polytope
