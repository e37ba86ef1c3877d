// Dense clouds (issue 12, "a 5-million-point cloud takes 84 s"): the star polytope is built from the nearest
// point per direction cell, in large mode above kDenseCloudPoints points in the box, in paper mode from
// kPaperCellsFrom points whenever the cells keep at most half of them; every point is still verified.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "guarantees.hpp"
#include "polytope/pipeline.hpp"
#include "polytope/polytope.hpp"

namespace topomap::polytope {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A cube map of kDenseCells^2 cells per face holds at most this many nearest points; the box adds its own.
constexpr std::size_t kMostHullInputs = 6 * kDenseCells * kDenseCells + 6 * 4 * 4;

std::vector<Eigen::Vector3d> sphere_points(std::size_t n, double radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector3d> points(n);
  for (auto& p : points) {
    const Eigen::Vector3d d(normal(rng), normal(rng), normal(rng));
    p = radius * d.normalized();
  }
  return points;
}

/// Walls, floor and ceiling of a room centred off the query, uniformly by area, plus pillars near the query
/// that only some of the directions' nearest points see.
std::vector<Eigen::Vector3d> room_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  points.reserve(n);
  while (points.size() < n) {
    const double a = u(rng), b = u(rng);
    const int face = static_cast<int>(u(rng) * 8.0);
    if (face == 0) points.emplace_back(-8 + 16 * a, -8 + 16 * b, -2.0);
    if (face == 1) points.emplace_back(-8 + 16 * a, -8 + 16 * b, 4.0);
    if (face == 2) points.emplace_back(-8.0, -8 + 16 * a, -2 + 6 * b);
    if (face == 3) points.emplace_back(8.0, -8 + 16 * a, -2 + 6 * b);
    if (face == 4) points.emplace_back(-8 + 16 * a, -8.0, -2 + 6 * b);
    if (face == 5) points.emplace_back(-8 + 16 * a, 8.0, -2 + 6 * b);
    if (face >= 6) {  // two thin pillars, radius 5 cm, at (3, 1) and (-2, -3)
      const Eigen::Vector2d c = face == 6 ? Eigen::Vector2d(3.0, 1.0) : Eigen::Vector2d(-2.0, -3.0);
      points.emplace_back(c.x() + 0.05 * std::cos(2 * kPi * a), c.y() + 0.05 * std::sin(2 * kPi * a),
                          -2 + 6 * b);
    }
  }
  return points;
}

std::string describe(const Polytope& p) {
  return "volume " + std::to_string(p.volume()) + " m^3, " + std::to_string(p.plane_count()) + " planes, " +
         std::to_string(p.counts.flipped_points) + " flipped, " + std::to_string(p.counts.repair_planes) +
         " repair planes";
}

TEST(DenseCloud, SphereOfHalfAMillionPointsIsPointFreeFromTheCellNearestPoints) {
  const double radius = 8.0;
  // Half a million points: dense enough for the cells' polytope to be inscribed in the sphere.
  static_assert(kDenseCloudPoints < 450000, "the sphere must be above the dense-cloud threshold");
  const auto points = sphere_points(450000, radius, 7);
  for (Mode mode : {Mode::paper, Mode::large}) {
    Options options;
    options.mode = mode;
    const Polytope p = generate(points, Eigen::Vector3d::Zero(), options);
    const std::string what = describe(p);
    EXPECT_EQ(points_strictly_inside(p, points), 0u) << what;
    EXPECT_EQ(p.count_strictly_inside(points, kInsideTolerance), 0u) << what;
    EXPECT_LE(p.counts.flipped_points, kMostHullInputs) << what;
    // The polytope of the nearest point per cell is inscribed in the sphere: within 0.5 % of its volume.
    const double ball = 4.0 / 3.0 * kPi * radius * radius * radius;
    EXPECT_GE(p.volume(), 0.995 * ball) << what;
    EXPECT_LE(p.volume(), ball) << what;
    EXPECT_TRUE(p.contains(Eigen::Vector3d::Zero())) << what;
  }
}

TEST(DenseCloud, RoomWithThinPillarsIsPointFreeAndNoSmallerThanFromASparseSubset) {
  const auto points = room_points(500000, 3);
  Options options;
  options.mode = Mode::large;  // its threshold is a count of points; paper mode's, what the cells keep
  const Polytope dense = generate(points, Eigen::Vector3d::Zero(), options);
  const std::string what = describe(dense);
  EXPECT_EQ(points_strictly_inside(dense, points), 0u) << what;
  EXPECT_LE(dense.counts.flipped_points, kMostHullInputs) << what;
  EXPECT_GT(dense.query_depth, 0.0) << what;
  EXPECT_EQ(dense.counts.star_cells, kDenseCells) << what;
  // Below the threshold every point is flipped: the dense path is reached only above it.
  const std::vector<Eigen::Vector3d> sparse(points.begin(), points.begin() + kDenseCloudPoints);
  const Polytope all = generate(sparse, Eigen::Vector3d::Zero(), options);
  EXPECT_EQ(all.counts.flipped_points, sparse.size() + all.box_points.size());
  EXPECT_EQ(all.counts.star_cells, 0);
  EXPECT_EQ(points_strictly_inside(all, sparse), 0u);
  // Both are bounded by the same room and pillars: the dense result is not a sliver of it.
  EXPECT_GT(dense.volume(), 0.8 * all.volume()) << what << " against " << describe(all);
}

// Options::star_cells asks for the nearest point per direction cell on any cloud. Coarse cells (4 x 4 a face,
// 22 degrees across) leave many points in front of the star's triangles: the repair must cut every one off.
TEST(StarCells, EveryCellSizeGivesAPointFreePolytopeOnRandomCases) {
  std::size_t cases = 0, repaired = 0;
  for (unsigned seed = 0; seed < 80; ++seed) {
    testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    ++cases;
    for (int cells : {4, 16, 64}) {
      c.options.star_cells = cells;
      const Polytope p = generate(c.points, c.query, c.options);
      const std::string what =
          c.shape + " seed " + std::to_string(seed) + ", " + std::to_string(cells) + " cells: " + describe(p);
      EXPECT_EQ(points_strictly_inside(p, c.points), 0u) << what;
      EXPECT_TRUE(p.contains(c.query)) << what;
      EXPECT_LE(p.counts.flipped_points, 6u * cells * cells + p.box_points.size()) << what;
      repaired += p.counts.repaired_violations;
    }
  }
  EXPECT_GT(cases, 40u);
  EXPECT_GT(repaired, 0u);  // the coarse cells did leave points for the repair to find
}

TEST(StarCells, ARoomBelowTheDenseThresholdKeepsMostOfItsVolume) {
  const auto points = room_points(30000, 5);
  Options options;
  options.mode = Mode::large;  // below kDenseCloudPoints: every point unless asked
  const Polytope all = generate(points, Eigen::Vector3d::Zero(), options);
  options.star_cells = kDenseCells;
  const Polytope cells = generate(points, Eigen::Vector3d::Zero(), options);
  const std::string what = describe(cells) + " against " + describe(all);
  EXPECT_EQ(all.counts.flipped_points, points.size() + all.box_points.size());
  EXPECT_LE(cells.counts.flipped_points, kMostHullInputs) << what;
  EXPECT_EQ(points_strictly_inside(cells, points), 0u) << what;
  EXPECT_GT(cells.volume(), 0.8 * all.volume()) << what;
}

/// n points of a lidar-like scan: walls of a 12 m x 8 m room around the query seen in a band of
/// elevations (-15 to +15 degrees), so that they fill about a quarter of the cube map's directions.
std::vector<Eigen::Vector3d> band_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> azimuth(-kPi, kPi), elevation(-0.26, 0.26);
  std::vector<Eigen::Vector3d> points(n);
  for (auto& p : points) {
    const double a = azimuth(rng), e = elevation(rng);
    const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const double to_wall = std::min(6.0 / std::abs(d.x()), 4.0 / std::abs(d.y()));  // walls at x=+-6, y=+-4
    p = to_wall * d;
  }
  return points;
}

// Paper mode takes the cells whenever they keep at most half of the points (a scan: most of its points
// share directions), from kPaperCellsFrom points on; a cloud spread over every direction keeps nearly every
// point in the cells, and every point is flipped. Large mode flips every point up to kDenseCloudPoints.
TEST(StarCells, PaperModeTakesTheCellsWhereTheyKeepAtMostHalfOfThePoints) {
  struct Case {
    std::string name;
    std::vector<Eigen::Vector3d> points;
    Mode mode;
    bool cells;
  };
  const std::vector<Case> cases = {
      {"scan of 8000, paper", band_points(8000, 1), Mode::paper, true},
      {"scan of 8000, large", band_points(8000, 1), Mode::large, false},
      {"scan below kPaperCellsFrom, paper", band_points(kPaperCellsFrom, 2), Mode::paper, false},
      {"sphere of 5000, paper", sphere_points(5000, 2.5, 3), Mode::paper, false},
  };
  for (const Case& c : cases) {
    Options options;
    options.box.min = Eigen::Vector3d(-8, -8, -3), options.box.max = Eigen::Vector3d(8, 8, 3);
    options.mode = c.mode;
    const Polytope p = generate(c.points, Eigen::Vector3d::Zero(), options);
    const std::string what = c.name + ": " + describe(p);
    EXPECT_EQ(p.counts.star_cells, c.cells ? kDenseCells : 0) << what;
    if (c.cells)
      EXPECT_LE(p.counts.flipped_points - p.box_points.size(), c.points.size() / 2) << what;
    else
      EXPECT_EQ(p.counts.flipped_points, c.points.size() + p.box_points.size()) << what;
    EXPECT_EQ(points_strictly_inside(p, c.points), 0u) << what;
    EXPECT_TRUE(p.contains(Eigen::Vector3d::Zero())) << what;
  }
}

TEST(CountStrictlyInside, AgreesWithTheTestOfEveryPlaneOnRandomCases) {
  for (unsigned seed = 0; seed < 60; ++seed) {
    const testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    const Polytope p = generate(c.points, c.query, c.options);
    std::vector<Eigen::Vector3d> probes = c.points;  // the cloud, and points inside: the vertices pulled in
    for (const auto& v : p.vertices) probes.push_back(p.interior_point + 0.5 * (v - p.interior_point));
    probes.push_back(p.interior_point);
    probes.emplace_back(std::nan(""), 0.0, 0.0);
    for (double tolerance : {0.0, 1e-9, 1e-3}) {
      // Every plane for every point, in the same arithmetic (a row's dot product: a matrix product sums in
      // another order, and the cloud's points lie on planes to within its rounding).
      std::size_t every_plane = 0;
      for (const auto& x : probes) {
        bool inside = x.allFinite();
        for (Eigen::Index k = 0; k < p.A.rows(); ++k)
          inside = inside && p.A.row(k).dot(x) - p.b[k] < -tolerance;
        every_plane += inside ? 1 : 0;
      }
      EXPECT_GT(every_plane, 0u) << c.shape << " seed " << seed;  // the pulled-in vertices are inside
      EXPECT_EQ(p.count_strictly_inside(probes, tolerance), every_plane) << c.shape << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace topomap::polytope
