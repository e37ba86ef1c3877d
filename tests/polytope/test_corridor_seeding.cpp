// The corridor's seeding: the Thales-ball test that picks the next seed (detail::likely_holds) on
// hand-placed points, and, on the shared safe-flight-corridor benchmark maps, that the seeding wastes few
// generated polytopes while every guarantee still holds (checked here from the polytopes and the points,
// not from the corridor's own report).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "polytope/corridor.hpp"
#include "polytope/corridor_grid.hpp"
#include "polytope/corridor_piece.hpp"
#include "polytope/deepest_point.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

namespace poly = topomap::polytope;
using Eigen::Vector3d;

poly::detail::CloudGrid grid_of(const std::vector<Vector3d>& points) {
  poly::detail::CloudGrid grid;
  grid.build(points, 1.0);
  return grid;
}

TEST(CorridorSeeding, ThalesBallAndBoxDecideLikelyHolds) {
  poly::CorridorOptions options;  // box half (2, 2, 1) m, margin 0
  const Vector3d exit(0, 0, 0), seed(1.5, 0, 0);
  // Corners of the cloud's extent far away, and one point near the segment exit-seed.
  std::vector<Vector3d> cloud = {{-5, -5, -3}, {5, 5, 3}};
  EXPECT_TRUE(poly::detail::likely_holds(grid_of(cloud), exit, seed, options)) << "empty ball";
  // 0.74 m from the midpoint (0.75, 0, 0): inside the ball of radius 0.75 m, though 0.74 m off the path.
  cloud.emplace_back(0.75, 0.74, 0.0);
  EXPECT_FALSE(poly::detail::likely_holds(grid_of(cloud), exit, seed, options)) << "a point in the ball";
  cloud.back() = Vector3d(0.75, 0.76, 0.0);  // just outside it
  EXPECT_TRUE(poly::detail::likely_holds(grid_of(cloud), exit, seed, options));
  // The exit 1.96 m from the seed along x: outside its box shrunk by 0.05 m, whatever the ball.
  EXPECT_FALSE(poly::detail::likely_holds(grid_of(cloud), exit, Vector3d(1.96, 0, 0), options));
  cloud.pop_back();      // the ball of exit-(1.6, 0, 0) would hold (0.75, 0.76, 0)
  options.margin = 0.3;  // the box must hold the exit the margin + 0.05 m deep
  EXPECT_FALSE(poly::detail::likely_holds(grid_of(cloud), exit, Vector3d(1.7, 0, 0), options));
  EXPECT_TRUE(poly::detail::likely_holds(grid_of(cloud), exit, Vector3d(1.6, 0, 0), options));
}

/// The benchmark's guarantees on map `map`, checked independently; returns the corridor.
poly::Corridor checked_corridor(const std::string& dir, int map, poly::Mode mode) {
  const std::string m = std::to_string(map);
  const std::vector<Vector3d> cloud = topomap::io::read_xyz(dir + "/maps/map_" + m + ".xyz").points;
  const std::vector<Vector3d> path = topomap::io::read_xyz(dir + "/paths/map_" + m + ".txt").points;
  poly::CorridorOptions options;
  options.mode = mode;
  poly::Corridor c = poly::corridor(cloud, path, options);
  // Every path point, every 2 cm, in some polytope (1e-9 m).
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double length = (path[k + 1] - path[k]).norm();
    for (double s = 0.0; s <= length; s += 0.02) {
      const Vector3d x = path[k] + (s / length) * (path[k + 1] - path[k]);
      const bool covered = std::any_of(c.pieces.begin(), c.pieces.end(), [&](const poly::CorridorPiece& p) {
        return p.polytope.contains(x, 1e-9);
      });
      EXPECT_TRUE(covered) << "map " << map << " segment " << k << " at " << s << " m";
    }
  }
  poly::DeepestPointLp lp;
  for (std::size_t k = 0; k + 1 < c.pieces.size(); ++k) {
    const poly::Polytope &a = c.pieces[k].polytope, &b = c.pieces[k + 1].polytope;
    EXPECT_GT(lp.solve(a.A, a.b, b.A, b.b).depth, 0.0) << "map " << map << " pieces " << k << ", " << k + 1;
  }
  std::size_t inside = 0;
  for (const poly::CorridorPiece& piece : c.pieces)
    for (const Vector3d& x : cloud)
      inside += ((piece.polytope.A * x - piece.polytope.b).array() < -1e-9).all() ? 1 : 0;
  EXPECT_EQ(inside, 0u) << "map " << map;
  return c;
}

TEST(CorridorSeeding, BenchmarkMapsKeepMostGeneratedPolytopesAndEveryGuarantee) {
  TOPOMAP_REQUIRE_SHARED(dir, "bench/corridor");
  for (const poly::Mode mode : {poly::Mode::paper, poly::Mode::large}) {
    std::size_t generated = 0, kept = 0;
    for (const int map : {1, 3, 5}) {
      const poly::Corridor c = checked_corridor(dir, map, mode);
      generated += c.timings.generated;
      kept += c.pieces.size();
      EXPECT_GE(c.timings.generated, c.pieces.size());
    }
    // The try-far-first list this seeding replaced generated 1.6 polytopes per kept one on these maps
    // (165 for 99 in paper mode, 142 for 90 in large); the Thales-ball test 112 for 99 and 121 for 95.
    EXPECT_LE(static_cast<double>(generated), 1.35 * static_cast<double>(kept))
        << (mode == poly::Mode::paper ? "paper" : "large") << ": " << generated << " generated for " << kept
        << " kept";
  }
}

}  // namespace
