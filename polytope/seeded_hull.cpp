#include "polytope/seeded_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "polytope/direction_cells.hpp"
#include "polytope/qhull_hull.hpp"

namespace topomap::polytope {

namespace {

/// For each cube-map cell, the seed facet hit by the ray through the cell's centre: a walk start one or
/// two steps from any point of that cell.
void cell_start_facets(const ConvexHull3& seed, int g, std::vector<int>& start) {
  start.assign(static_cast<std::size_t>(6 * g * g), 0);
  int facet = 0;
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i < g; ++i)
      for (int j = 0; j < g; ++j) {
        Eigen::Vector3d centre;
        centre[face / 2] = face % 2 ? 1.0 : -1.0;
        centre[(face / 2 + 1) % 3] = (i + 0.5) * 2.0 / g - 1.0;
        centre[(face / 2 + 2) % 3] = (j + 0.5) * 2.0 / g - 1.0;
        facet = seed.locate(centre, facet);
        start[(face * g + i) * g + j] = facet;
      }
}

struct Buffers {
  std::vector<int> farthest;   ///< per sample cell, the farthest point's index
  std::vector<double> radius;  ///< its squared distance
  std::vector<int> cell;       ///< per point
  std::vector<double> squared_norm;
  std::vector<int> sample_points;
  std::vector<Eigen::Vector3d> sample;
  std::vector<char> is_seed_vertex;
  std::vector<int> start;  ///< per cell, walk start
  std::vector<int> to_test;
  std::vector<std::pair<int, int>> outside;
};

/// The quickhull result, seeded when that helps.
bool grow_hull(const std::vector<Eigen::Vector3d>& points, double tolerance, ConvexHull3& scratch,
               ConvexHull3& hull) {
  const int n = static_cast<int>(points.size());
  if (n < 150) return hull.compute(points, tolerance);
  const int g = std::clamp(static_cast<int>(std::sqrt(n / 80.0)), 4, 24);
  thread_local Buffers buffers;  // kept between calls: no allocation once warm
  auto& [farthest, radius, cell, squared_norm, sample_points, sample, is_seed_vertex, start, to_test,
         outside] = buffers;
  farthest.assign(static_cast<std::size_t>(6 * g * g), -1);
  radius.assign(farthest.size(), -1.0);
  cell.resize(static_cast<std::size_t>(n));
  squared_norm.resize(static_cast<std::size_t>(n));
  bool all_nonzero = true;
  for (int i = 0; i < n; ++i) {  // independent iterations: the divisions of cube_cell overlap
    squared_norm[i] = points[i].squaredNorm();
    all_nonzero = all_nonzero && squared_norm[i] > 0.0;
    cell[i] = cube_cell(points[i], g);
  }
  if (!all_nonzero) return hull.compute(points, tolerance);
  for (int i = 0; i < n; ++i) {
    const int c = cell[i];
    const bool farther = squared_norm[i] > radius[c];  // selects, not branches: unpredictable comparison
    radius[c] = farther ? squared_norm[i] : radius[c];
    farthest[c] = farther ? i : farthest[c];
  }
  sample_points.clear();
  sample.clear();
  for (int i : farthest)
    if (i >= 0) sample_points.push_back(i), sample.push_back(points[i]);
  if (!scratch.compute(sample, tolerance)) return hull.compute(points, tolerance);
  double inradius = std::numeric_limits<double>::infinity();  // of the seed hull about the origin
  for (double d : scratch.offsets()) {
    if (!(d > tolerance)) return hull.compute(points, tolerance);
    inradius = std::min(inradius, d);
  }
  is_seed_vertex.assign(static_cast<std::size_t>(n), 0);
  for (int v : scratch.vertices()) is_seed_vertex[sample_points[v]] = 1;
  const double ball = (inradius - 2.0 * tolerance) * (inradius - 2.0 * tolerance);
  cell_start_facets(scratch, g, start);
  // The points left to test: not a seed vertex already, not inside the seed's inscribed ball. Collected
  // without a branch (which would mispredict for about every other point), then walked.
  to_test.resize(static_cast<std::size_t>(n));
  std::size_t n_test = 0;
  for (int i = 0; i < n; ++i) {
    to_test[n_test] = i;
    n_test += static_cast<std::size_t>(static_cast<int>(!is_seed_vertex[i]) &
                                       static_cast<int>(squared_norm[i] >= ball));
  }
  outside.clear();
  int previous_cell = -1, previous_facet = 0;
  for (std::size_t k = 0; k < n_test; ++k) {
    const int i = to_test[k];
    // Scans list their points in firing order: the previous point's facet, when in the same cell, is the
    // nearer start.
    const int facet = scratch.locate(points[i], cell[i] == previous_cell ? previous_facet : start[cell[i]]);
    previous_cell = cell[i], previous_facet = facet;
    if (scratch.normals()[facet].dot(points[i]) - scratch.offsets()[facet] > tolerance)
      outside.emplace_back(i, facet);
  }
  hull.extend(points, scratch, sample_points, outside, tolerance);
  return true;
}

}  // namespace

bool seeded_hull(const std::vector<Eigen::Vector3d>& points, double tolerance, ConvexHull3& scratch,
                 ConvexHull3& hull) {
  // The tolerance decisions leave concavities of tens of tolerances and points a few tolerances out; a fold
  // leaves far more.
  if (grow_hull(points, tolerance, scratch, hull) &&
      hull.valid_around_origin(points, tolerance, 100.0 * tolerance))
    return true;
  return qhull_hull(points, hull);
}

}  // namespace topomap::polytope
