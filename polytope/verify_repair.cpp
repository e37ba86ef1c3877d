#include "polytope/verify_repair.hpp"

#include "polytope/direction_cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace topomap::polytope {

std::pair<double, int> outermost(const Planes& planes, const Eigen::Vector3d& p) {
  double best = -std::numeric_limits<double>::infinity();
  int arg = -1;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const double s = planes[i].signed_distance(p);
    if (s > best) best = s, arg = static_cast<int>(i);
  }
  return {best, arg};
}

namespace {

/// Planes sharing a vertex, from the faces: the edges of the dual hull's graph and some more.
std::vector<std::vector<int>> plane_neighbours(const std::vector<std::vector<int>>& faces) {
  int n_vertices = 0;
  for (const auto& f : faces)
    for (int v : f) n_vertices = std::max(n_vertices, v + 1);
  std::vector<std::vector<int>> planes_at(static_cast<std::size_t>(n_vertices));
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int v : faces[i]) planes_at[v].push_back(static_cast<int>(i));
  std::vector<std::vector<int>> neighbours(faces.size());
  for (const auto& at : planes_at)
    for (int i : at)
      for (int j : at)
        if (i != j) neighbours[i].push_back(j);
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return neighbours;
}

/// The plane maximising n_i.p / offset_i (the one p's ray from the query leaves through): a linear function
/// of the dual points n_i / offset_i, so greedy ascent over the dual hull's graph ends at the maximum.
int exit_plane(const Planes& planes, const std::vector<std::vector<int>>& neighbours,
               const Eigen::Vector3d& p, int start) {
  int best = start;
  double best_ratio = planes[best].n.dot(p) / planes[best].offset;
  for (bool moved = true; moved;) {
    moved = false;
    for (int j : neighbours[best]) {
      const double ratio = planes[j].n.dot(p) / planes[j].offset;
      if (ratio > best_ratio) best_ratio = ratio, best = j, moved = true;
    }
  }
  return best;
}

}  // namespace

void find_violators(const Planes& planes, const std::vector<std::vector<int>>* faces,
                    const std::vector<Eigen::Vector3d>& points_local, std::size_t count, double tolerance,
                    std::vector<int>& violators, double bounding_radius, std::size_t max_violators) {
  violators.clear();
  const int m = static_cast<int>(planes.size());
  if (m == 0) {
    for (std::size_t j = 0; j < count; ++j) violators.push_back(static_cast<int>(j));
    return;
  }
  const bool walk = faces != nullptr && faces->size() == planes.size() && m > 512;
  const std::vector<std::vector<int>> neighbours =
      walk ? plane_neighbours(*faces) : std::vector<std::vector<int>>{};
  // Points in similar directions from the query are usually cut off by the same plane: remember it per cell.
  // About as many cells as planes, so that a cell's remembered plane is its points' exit plane or next to it
  // (a 3000-plane polytope of a sampled sphere: 96 cells cost 5 s over 5 million points, a walk for each).
  const int cells = std::clamp(static_cast<int>(std::sqrt(m / 6.0)), 4, 128);
  thread_local std::vector<int> cached;
  cached.assign(static_cast<std::size_t>(6 * cells * cells), 0);
  // Only points within the bounding ball can be inside.
  const double far_squared = bounding_radius * bounding_radius;
  constexpr int kMostTrust = 8;
  int last = 0, trust = kMostTrust / 2;
  for (std::size_t j = 0; j < count && violators.size() < max_violators; ++j) {
    const Eigen::Vector3d& p = points_local[j];
    // Scans list their points in firing order, so the plane of the previous point is tried first, which
    // needs no cell; but only while it keeps working: in a cloud of random order it is a wasted test.
    if (trust > 0) {
      if (planes[last].signed_distance(p) >= -tolerance) {
        trust += trust < kMostTrust ? 1 : 0;
        continue;
      }
      trust = std::max(0, trust - 2);
    }
    if (p.squaredNorm() > far_squared) continue;
    const int cell = cube_cell(p, cells);
    if (planes[cached[cell]].signed_distance(p) >= -tolerance) {
      trust += cached[cell] == last ? 1 : 0;  // the previous point's plane would have done
      last = cached[cell];
      continue;
    }
    if (walk) {
      const int exit = exit_plane(planes, neighbours, p, cached[cell]);
      if (planes[exit].signed_distance(p) >= -tolerance) {
        cached[cell] = last = exit;
        continue;
      }
    }
    int found = -1;
    for (int i = 0; i < m; ++i)
      if (planes[i].signed_distance(p) >= -tolerance) {
        found = i;
        break;
      }
    if (found >= 0)
      cached[cell] = last = found;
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
    Plane& near = planes[nearest];
    const double shifted = near.n.dot(p);
    if (shifted >= margin + tolerance && near.source.kind != PlaneSource::Kind::ray) {
      // The nearest plane is moved onto the point, not copied: the tighter copy makes the original
      // redundant anyway, and a copy within about the tolerance of it (a point 1.01e-9 m inside) was
      // dropped by the redundancy removal as a face of fewer than three distinct vertices, so the point
      // came back on every pass until verify-and-repair gave up (GenerateStress, seed 16085 moved 1e6 m).
      near.offset = shifted;
      if (near.source.kind == PlaneSource::Kind::box) near.source.kind = PlaneSource::Kind::axis;
      near.source.offset_ref = refs[j];
      near.source.offset_at_margin = false;
      ++added;
      continue;
    }
    Plane plane;
    plane.n = p.normalized();
    plane.offset = p.norm();
    plane.source.kind = PlaneSource::Kind::ray;
    plane.source.offset_ref = refs[j];
    plane.source.offset_at_margin = false;
    planes.push_back(plane);
    ++added;
  }
  return added;
}

}  // namespace topomap::polytope
