// polytope::corridor on a hand-made L-shaped hallway (two walls with a bend): the corridor covers the path,
// consecutive polytopes overlap, no point is inside, the margin holds; each bad input is refused naming
// the waypoint. Every property is checked here from the polytopes and the points, not from the
// corridor's own report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "polytope/corridor.hpp"
#include "polytope/corridor_grid.hpp"
#include "polytope/deepest_point.hpp"

namespace {

namespace poly = topomap::polytope;
using Eigen::Vector3d;

/// Points every 0.1 m on a vertical wall from (x0, y0) to (x1, y1), z in [0, 2].
void wall(std::vector<Vector3d>& points, double x0, double y0, double x1, double y1) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int n = static_cast<int>(std::round(length / 0.1));
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k <= 20; ++k) {
      const double t = static_cast<double>(i) / n;
      points.emplace_back(x0 + t * (x1 - x0), y0 + t * (y1 - y0), 0.1 * k);
    }
}

/// A hallway 2 m wide and 2 m high along x from x = 0 to 7, turning left into +y at x in [5, 7] up to
/// y = 6; closed at both ends. No floor or ceiling points: the cloud's extent (z in [0, 2]) bounds z.
std::vector<Vector3d> hallway() {
  std::vector<Vector3d> p;
  wall(p, 0, -1, 7, -1);  // outer walls
  wall(p, 7, -1, 7, 6);
  wall(p, 0, 1, 5, 1);  // inner walls (the bend's inner corner at (5, 1))
  wall(p, 5, 1, 5, 6);
  wall(p, 0, -1, 0, 1);  // end caps
  wall(p, 5, 6, 7, 6);
  return p;
}

const std::vector<Vector3d> kPath = {{0.5, 0.0, 1.0}, {6.0, 0.0, 1.0}, {6.0, 5.5, 1.0}};

/// Distance from x to the polytope {A y <= b} by Dykstra's alternating projections (converges to the
/// projection of x onto the intersection), metres.
double distance_to(const poly::Polytope& p, const Vector3d& x) {
  const Eigen::Index m = p.A.rows();
  std::vector<Vector3d> increment(static_cast<std::size_t>(m), Vector3d::Zero());
  Vector3d y = x;
  for (int iteration = 0; iteration < 3000; ++iteration)
    for (Eigen::Index i = 0; i < m; ++i) {
      const Vector3d z = y + increment[static_cast<std::size_t>(i)];
      const Vector3d n = p.A.row(i).transpose();
      const double excess = n.dot(z) - p.b[i];
      y = excess > 0.0 ? Vector3d(z - excess * n) : z;
      increment[static_cast<std::size_t>(i)] = z - y;
    }
  return (y - x).norm();
}

struct Case {
  poly::Mode mode;
  double margin;
  int star_cells = poly::CorridorOptions{}.star_cells;  ///< 0: every point; 4: coarse, many repairs
};

class CorridorScene : public ::testing::TestWithParam<Case> {};

TEST_P(CorridorScene, CoversThePathOverlapsAndIsPointFree) {
  const std::vector<Vector3d> cloud = hallway();
  poly::CorridorOptions options;
  options.mode = GetParam().mode;
  options.margin = GetParam().margin;
  options.star_cells = GetParam().star_cells;
  const poly::Corridor c = poly::corridor(cloud, kPath, options);
  ASSERT_GE(c.pieces.size(), 2u) << "the bend cannot be one convex free polytope";
  EXPECT_TRUE(c.path_covered);
  // Every path point (every 5 mm) is in some polytope.
  for (std::size_t k = 0; k + 1 < kPath.size(); ++k) {
    const double length = (kPath[k + 1] - kPath[k]).norm();
    for (double s = 0.0; s <= length; s += 0.005) {
      const Vector3d x = kPath[k] + (s / length) * (kPath[k + 1] - kPath[k]);
      const bool covered = std::any_of(c.pieces.begin(), c.pieces.end(), [&](const poly::CorridorPiece& p) {
        return p.polytope.contains(x, 1e-9);
      });
      EXPECT_TRUE(covered) << "segment " << k << " at " << s << " m: (" << x.transpose()
                           << ") is in no polytope";
    }
  }
  // Consecutive polytopes overlap with positive depth; the reported point is inside both.
  poly::DeepestPointLp lp;
  double min_depth = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < c.pieces.size(); ++k) {
    const poly::Polytope &a = c.pieces[k].polytope, &b = c.pieces[k + 1].polytope;
    const double depth = lp.solve(a.A, a.b, b.A, b.b).depth;
    EXPECT_GT(depth, 0.0) << "pieces " << k << " and " << k + 1;
    EXPECT_TRUE(a.contains(c.pieces[k].overlap_point, 1e-9) && b.contains(c.pieces[k].overlap_point, 1e-9));
    min_depth = std::min(min_depth, depth);
  }
  EXPECT_NEAR(c.min_overlap_depth, min_depth, 1e-9);
  // No point strictly inside any polytope, and with a margin none within it of any polytope.
  std::size_t inside = 0, too_close = 0;
  for (const poly::CorridorPiece& piece : c.pieces) {
    const poly::Polytope& p = piece.polytope;
    EXPECT_TRUE(p.contains(piece.seed, 1e-12)) << "the seed is on the path and in its polytope";
    for (const Vector3d& x : cloud) {
      const Eigen::VectorXd slack = p.A * x - p.b;
      inside += (slack.array() < -1e-9).all() ? 1 : 0;
      // A plane with the point beyond it by the margin or more: at least that far from the polytope.
      if (options.margin > 0.0 && slack.maxCoeff() < options.margin)
        too_close += distance_to(p, x) < options.margin - 1e-4 ? 1 : 0;
    }
  }
  EXPECT_EQ(inside, 0u);
  EXPECT_EQ(inside, poly::points_strictly_inside(c, cloud));
  EXPECT_EQ(too_close, 0u) << "points within the margin " << options.margin << " m of a polytope";
  double volume = 0.0;
  std::size_t planes = 0;
  for (const auto& piece : c.pieces)
    volume += piece.polytope.volume(), planes += piece.polytope.plane_count();
  EXPECT_NEAR(c.volume_m3, volume, 1e-9);
  EXPECT_EQ(c.planes, planes);
}

INSTANTIATE_TEST_SUITE_P(Modes, CorridorScene,
                         ::testing::Values(Case{poly::Mode::paper, 0.0}, Case{poly::Mode::paper, 0.3},
                                           Case{poly::Mode::large, 0.0}, Case{poly::Mode::large, 0.3},
                                           Case{poly::Mode::paper, 0.0, 0}, Case{poly::Mode::paper, 0.3, 0},
                                           Case{poly::Mode::large, 0.3, 0}, Case{poly::Mode::paper, 0.0, 4},
                                           Case{poly::Mode::large, 0.3, 4}));

TEST(Corridor, TheMarginMakesPolytopesSmaller) {
  const std::vector<Vector3d> cloud = hallway();
  poly::CorridorOptions options;
  const double free_volume = poly::corridor(cloud, kPath, options).pieces.front().polytope.volume();
  options.margin = 0.3;
  const poly::Corridor shrunk = poly::corridor(cloud, kPath, options);
  EXPECT_LT(shrunk.pieces.front().polytope.volume(), free_volume);
}

/// The message of the CorridorError corridor() throws, and the waypoint it names.
std::string error_of(const std::vector<Vector3d>& path, double margin, std::size_t& waypoint) {
  poly::CorridorOptions options;
  options.margin = margin;
  try {
    poly::corridor(hallway(), path, options);
  } catch (const poly::CorridorError& e) {
    waypoint = e.waypoint();
    return e.what();
  }
  return "no error";
}

TEST(Corridor, BadPathsAreRefusedNamingTheWaypoint) {
  std::size_t k = 99;
  std::string e = error_of({}, 0.0, k);
  EXPECT_NE(e.find("the path is empty"), std::string::npos) << e;
  e = error_of({{1, 0, 1}}, 0.0, k);
  EXPECT_NE(e.find("single waypoint 0 (1, 0, 1)"), std::string::npos) << e;
  EXPECT_EQ(k, 0u);
  // 0.15 m from the inner wall y = 1, margin 0.3 m.
  e = error_of({{0.5, 0, 1}, {3, 0.85, 1}, {6, 0, 1}}, 0.3, k);
  EXPECT_NE(e.find("waypoint 1 (3, 0.85, 1) is 0.15 m from the point"), std::string::npos) << e;
  EXPECT_NE(e.find("not more than the margin 0.3 m"), std::string::npos) << e;
  EXPECT_EQ(k, 1u);
  // Above the cloud (its extent ends at z = 2).
  e = error_of({{0.5, 0, 1}, {6, 0, 1}, {6, 3, 2.5}}, 0.0, k);
  EXPECT_NE(e.find("waypoint 2 (6, 3, 2.5) is outside the cloud's extent"), std::string::npos) << e;
  EXPECT_EQ(k, 2u);
  e = error_of({{0.5, 0, 1}, {std::nan(""), 0, 1}}, 0.0, k);
  EXPECT_NE(e.find("waypoint 1 (nan, 0, 1) is not finite"), std::string::npos) << e;
  // Both waypoints are free, but the straight segment cuts through the inner corner's walls.
  e = error_of({{0.5, 0, 1}, {6, 5.5, 1}}, 0.0, k);
  EXPECT_NE(e.find("the path between waypoint 0 (0.5, 0, 1) and waypoint 1 (6, 5.5, 1) cannot be covered"),
            std::string::npos)
      << e;
  EXPECT_EQ(k, 0u);
}

TEST(Corridor, OptionsOutOfRangeAreRefused) {
  poly::CorridorOptions options;
  options.margin = -1.0;
  EXPECT_THROW(poly::corridor(hallway(), kPath, options), std::invalid_argument);
  options = {};
  options.box_half.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(poly::corridor(hallway(), kPath, options), std::invalid_argument);
  options = {};
  options.min_overlap_depth = 0.0;
  EXPECT_THROW(poly::corridor(hallway(), kPath, options), std::invalid_argument);
  for (int cells : {-1, 257}) {
    options = {};
    options.star_cells = cells;
    EXPECT_THROW(poly::corridor(hallway(), kPath, options), std::invalid_argument) << cells;
  }
}

TEST(CorridorGrid, CropsExactlyTheBoxAndFindsTheNearestPoint) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<Vector3d> cloud(20000);
  for (auto& p : cloud) p = Vector3d(u(rng), u(rng), 0.3 * u(rng));
  cloud.emplace_back(std::nan(""), 0.0, 0.0);  // dropped
  poly::detail::CloudGrid grid;
  grid.build(cloud, 0.7);
  EXPECT_EQ(grid.size(), cloud.size() - 1);
  std::vector<Vector3d> cropped;
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3d c(u(rng), u(rng), u(rng)), h(0.2 + std::abs(u(rng)), 0.2 + std::abs(u(rng)), 1.0);
    poly::Box box;
    box.min = c - h;
    box.max = c + h;
    grid.crop(box, cropped);
    std::size_t expected = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : cloud) {
      if (!p.allFinite()) continue;
      expected += (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all() ? 1 : 0;
      nearest = std::min(nearest, (p - c).norm());
    }
    EXPECT_EQ(cropped.size(), expected);
    for (const auto& p : cropped)
      EXPECT_TRUE((p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all());
    const double found = grid.nearest_within(c, 2.0);
    EXPECT_EQ(found, nearest <= 2.0 ? nearest : std::numeric_limits<double>::infinity());
  }
}

}  // namespace
