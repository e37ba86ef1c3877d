#include "polytope/seeded_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "polytope/direction_cells.hpp"
#include "polytope/qhull_hull.hpp"

namespace topomap::polytope {

namespace {

/// The floor planes' offsets are lowered by this many hull tolerances, plus this fraction of the seed's
/// inradius for the rounding of the corner hits: far above the hull's tolerance-level concavities (tens of
/// tolerances), so a point the floor test skips is not one a walk would have found outside.
constexpr double kFloorSlackTolerances = 1000.0;
constexpr double kFloorSlackRelative = 1e-12;
/// Points per occupied cell from which the floor planes are worked out.
constexpr int kFloorPointsPerCell = 32;

/// Direction of the cube map's grid point (i, j) on cube face `face` (cell (i, j)'s centre is at i + 0.5,
/// j + 0.5; its corners at the integers).
Eigen::Vector3d grid_direction(int face, double i, double j, int g) {
  Eigen::Vector3d u;
  u[face / 2] = face % 2 ? 1.0 : -1.0;
  u[(face / 2 + 1) % 3] = i * 2.0 / g - 1.0;
  u[(face / 2 + 2) % 3] = j * 2.0 / g - 1.0;
  return u;
}

/// A plane under the seed hull through three of its boundary points, the origin on its inner side: unit
/// normal and offset lowered by `slack`; (0, 0, 0, -1), which holds no point, when they are collinear.
Eigen::Vector4d floor_plane(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            double slack) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double norm = n.norm();
  if (!(norm > 0.0)) return {0.0, 0.0, 0.0, -1.0};
  n /= norm;
  if (n.dot(a) < 0.0) n = -n;
  return {n.x(), n.y(), n.z(), n.dot(a) - slack};
}

/// For each occupied cube-map cell (occupied[c]): the walk start, the seed facet hit by the ray through the
/// cell's centre (one or two steps from any point of the cell); and two planes under the seed hull, those of
/// the triangles (c00, c10, c11) and (c00, c11, c01) through the points where the rays along the cell's
/// corner directions leave the hull. Within the cell's cone a point below both planes is inside one of the
/// two tetrahedra over those triangles and the origin, which the hull contains (it is convex and holds the
/// origin): it is no hull vertex and needs no walk. Scans fill a few cells of the cube map (their elevation
/// band), so only occupied cells are worked out.
void cell_guides(const ConvexHull3& seed, int g, const std::vector<int>& occupied, bool with_floor,
                 double slack, std::vector<int>& start, std::vector<Eigen::Vector4d>& floor,
                 std::vector<Eigen::Vector3d>& hit, std::vector<char>& hit_known) {
  const int corners = g + 1;
  start.assign(occupied.size(), 0);
  floor.resize(2 * occupied.size());
  hit.resize(static_cast<std::size_t>(6 * corners * corners));
  hit_known.assign(hit.size(), 0);
  int facet = 0;
  const auto corner_hit = [&](int face, int i, int j) -> const Eigen::Vector3d& {
    const std::size_t k = static_cast<std::size_t>((face * corners + i) * corners + j);
    if (!hit_known[k]) {
      const Eigen::Vector3d u = grid_direction(face, i, j, g);
      facet = seed.locate(u, facet);
      const double t = seed.offsets()[facet] / seed.normals()[facet].dot(u);
      // A ray that does not leave through a facet ahead (never, for a valid hull about the origin) gives a
      // NaN corner, and its cell's planes then hold no point.
      hit[k] = t > 0.0 && t < std::numeric_limits<double>::infinity()
                   ? Eigen::Vector3d(t * u)
                   : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
      hit_known[k] = 1;
    }
    return hit[k];
  };
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i < g; ++i)
      for (int j = 0; j < g; ++j) {
        const std::size_t c = static_cast<std::size_t>((face * g + i) * g + j);
        if (occupied[c] < 0) continue;
        facet = seed.locate(grid_direction(face, i + 0.5, j + 0.5, g), facet);
        start[c] = facet;
        if (!with_floor) continue;
        const Eigen::Vector3d c00 = corner_hit(face, i, j), c10 = corner_hit(face, i + 1, j);
        const Eigen::Vector3d c11 = corner_hit(face, i + 1, j + 1), c01 = corner_hit(face, i, j + 1);
        floor[2 * c] = floor_plane(c00, c10, c11, slack);
        floor[2 * c + 1] = floor_plane(c00, c11, c01, slack);
      }
}

struct Buffers {
  std::vector<Eigen::Vector4d> floor;  ///< per cell, two planes under the seed hull
  std::vector<Eigen::Vector3d> hit;    ///< per cell corner, where its ray leaves the seed hull
  std::vector<char> hit_known;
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

/// Fills b.to_test with the points left to walk, returns their number: not a seed vertex already, not inside
/// the seed's inscribed ball (squared radius `ball`), and with kFloorTest not under their cell's floor
/// planes. Collected without a branch (which would mispredict for about every other point).
template <bool kFloorTest>
std::size_t collect_to_test(const std::vector<Eigen::Vector3d>& points, double ball, Buffers& b) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    b.to_test[count] = static_cast<int>(i);
    int keep = static_cast<int>(!b.is_seed_vertex[i]) & static_cast<int>(b.squared_norm[i] >= ball);
    if constexpr (kFloorTest) {
      const Eigen::Vector4d& f0 = b.floor[2 * static_cast<std::size_t>(b.cell[i])];
      const Eigen::Vector4d& f1 = b.floor[2 * static_cast<std::size_t>(b.cell[i]) + 1];
      keep &= static_cast<int>(!(f0.head<3>().dot(points[i]) < f0[3] && f1.head<3>().dot(points[i]) < f1[3]));
    }
    count += static_cast<std::size_t>(keep);
  }
  return count;
}

/// The quickhull result, seeded when that helps.
bool grow_hull(const std::vector<Eigen::Vector3d>& points, double tolerance, ConvexHull3& scratch,
               ConvexHull3& hull) {
  const int n = static_cast<int>(points.size());
  if (n < 150) return hull.compute(points, tolerance);
  const int g = std::clamp(static_cast<int>(std::sqrt(n / 80.0)), 4, 24);
  thread_local Buffers buffers;  // kept between calls: no allocation once warm
  auto& [floor, hit, hit_known, farthest, radius, cell, squared_norm, sample_points, sample, is_seed_vertex,
         start, to_test, outside] = buffers;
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
  // The floor planes cost a few walks a cell; they pay where a cell holds many points (a scan's elevation
  // band), not on clouds spread over every direction.
  const bool with_floor = n >= kFloorPointsPerCell * static_cast<int>(sample.size());
  cell_guides(scratch, g, farthest, with_floor,
              kFloorSlackTolerances * tolerance + kFloorSlackRelative * inradius, start, floor, hit,
              hit_known);
  // The points left to test (collect_to_test), then walked.
  to_test.resize(static_cast<std::size_t>(n));
  const std::size_t n_test = with_floor ? collect_to_test<true>(points, ball, buffers)
                                        : collect_to_test<false>(points, ball, buffers);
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
