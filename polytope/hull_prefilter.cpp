#include "polytope/hull_prefilter.hpp"

#include "polytope/direction_cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace topomap::polytope {

void hull_candidates(const std::vector<Eigen::Vector3d>& points, double tolerance, ConvexHull3& scratch,
                     std::vector<int>& keep) {
  const int n = static_cast<int>(points.size());
  keep.clear();
  auto keep_all = [&] {
    keep.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) keep[i] = i;
  };
  if (n < 1000) return keep_all();
  const int g = std::clamp(static_cast<int>(std::sqrt(n / 150.0)), 4, 24);
  std::vector<int> farthest(static_cast<std::size_t>(6 * g * g), -1);
  std::vector<double> radius(farthest.size(), -1.0);
  std::vector<int> cell(static_cast<std::size_t>(n));
  std::vector<double> squared_norm(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double r = points[i].squaredNorm();
    if (!(r > 0.0)) return keep_all();
    squared_norm[i] = r;
    const int c = cube_cell(points[i], g);
    cell[i] = c;
    const bool farther = r > radius[c];  // selects, not branches: the comparison is unpredictable
    radius[c] = farther ? r : radius[c];
    farthest[c] = farther ? i : farthest[c];
  }
  std::vector<Eigen::Vector3d> sample;
  std::vector<char> in_sample(static_cast<std::size_t>(n), 0);
  for (int i : farthest)
    if (i >= 0) sample.push_back(points[i]), in_sample[i] = 1;
  if (!scratch.compute(sample, tolerance)) return keep_all();
  double inradius = std::numeric_limits<double>::infinity();  // of the sample hull about the origin
  for (double d : scratch.offsets()) {
    if (!(d > tolerance)) return keep_all();
    inradius = std::min(inradius, d);
  }
  const double ball = (inradius - 2.0 * tolerance) * (inradius - 2.0 * tolerance);
  // Start each walk at the facet hit by the ray through its cell's centre: a step or two from the answer.
  std::vector<int> start(farthest.size(), 0);
  int facet = 0;
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i < g; ++i)
      for (int j = 0; j < g; ++j) {
        Eigen::Vector3d centre;
        centre[face / 2] = face % 2 ? 1.0 : -1.0;
        centre[(face / 2 + 1) % 3] = (i + 0.5) * 2.0 / g - 1.0;
        centre[(face / 2 + 2) % 3] = (j + 0.5) * 2.0 / g - 1.0;
        facet = scratch.locate(centre, facet);
        start[(face * g + i) * g + j] = facet;
      }
  for (int i = 0; i < n; ++i) {
    if (!in_sample[i]) {
      if (squared_norm[i] < ball) continue;  // inside the sample hull's inscribed ball
      facet = scratch.locate(points[i], start[cell[i]]);
      if (scratch.normals()[facet].dot(points[i]) - scratch.offsets()[facet] < -tolerance) continue;
    }
    keep.push_back(i);
  }
}

}  // namespace topomap::polytope
