// The hull grown from a sample's hull against the plain quickhull and qhull: same vertices, same volume,
// every point inside, on clouds around the origin of several shapes and sizes; the check of the result and
// the qhull fallback on nearly coplanar clouds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "polytope/convex_hull.hpp"
#include "polytope/qhull_hull.hpp"
#include "polytope/seeded_hull.hpp"
#include "tests/support/random_vector.hpp"

namespace topomap::polytope {
namespace {

double hull_volume(const std::vector<Eigen::Vector3d>& p, const std::vector<std::array<int, 3>>& triangles) {
  double v = 0.0;
  for (const auto& t : triangles) v += p[t[0]].dot(p[t[1]].cross(p[t[2]])) / 6.0;
  return v;
}

/// A lidar sweep of a 24 x 16 x 4 m room with a pillar, sphere-flipped (radius 30 m) about the sensor: 16
/// rings from -15 to +10 degrees, listed in firing order. Its points fill only the cube map's cells of that
/// elevation band and lie on the flipped walls, most of them just under the hull.
std::vector<Eigen::Vector3d> flipped_sweep(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  const int per_ring = std::max(1, n / 16);
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < per_ring; ++k)
    for (int ring = 0; ring < 16; ++ring) {
      const double azimuth = 2.0 * M_PI * k / per_ring,
                   elevation = (-15.0 + 25.0 * ring / 15.0) * M_PI / 180.0;
      const Eigen::Vector3d d(std::cos(elevation) * std::cos(azimuth),
                              std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      double range = std::min({12.0 / std::abs(d.x()), 8.0 / std::abs(d.y()), 2.0 / std::abs(d.z())});
      const double pillar = std::abs(azimuth - 1.0) < 0.15 ? 4.0 + 2.0 * std::abs(azimuth - 1.0) : range;
      range = std::min(range, pillar) + noise(rng);
      pts.push_back(d * (60.0 - range));  // |p'| = 2R - |p|
    }
  return pts;
}

/// Shapes that stress the seed: a thin shell (most points are vertices), a ball (few are), a flat slab
/// (the seed's inscribed ball is small), a shell with a dense cluster near the origin, and a flipped lidar
/// sweep (the floor test under the seed skips most of its points).
std::vector<Eigen::Vector3d> cloud(int shape, int n, std::mt19937& rng) {
  if (shape == 4) return flipped_sweep(n, rng);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d d = topomap::testing::random_vector(g, rng);
    d.normalize();
    switch (shape) {
      case 0:
        pts.push_back(d * (20.0 + 0.5 * u(rng)));
        break;
      case 1:
        pts.push_back(d * 10.0 * std::cbrt(u(rng)));
        break;
      case 2:
        pts.emplace_back(8.0 * d.x(), 8.0 * d.y(), 0.3 * d.z());
        break;
      default:
        pts.push_back(i % 3 ? d * 15.0 : Eigen::Vector3d(d * 0.05 + Eigen::Vector3d(0.1, 0, 0)));
        break;
    }
  }
  return pts;
}

TEST(SeededHull, SameHullAsPlainQuickhullAndQhull) {
  std::mt19937 rng(5);
  ConvexHull3 scratch, seeded, plain;
  for (int trial = 0; trial < 75; ++trial) {
    const int shape = trial % 5, n = 150 + 83 * trial;
    const std::vector<Eigen::Vector3d> pts = cloud(shape, n, rng);
    ASSERT_TRUE(seeded_hull(pts, 1e-9, scratch, seeded)) << "trial " << trial;
    ASSERT_TRUE(plain.compute(pts, 1e-9));
    EXPECT_EQ(seeded.vertices(), plain.vertices()) << "trial " << trial << " shape " << shape;
    std::vector<std::array<int, 3>> reference;
    ASSERT_TRUE(qhull_triangles(pts, reference));
    const double volume = hull_volume(pts, reference);
    EXPECT_NEAR(hull_volume(pts, seeded.triangles()), volume, 1e-9 * volume) << "trial " << trial;
    if (n < 2000) {  // every point inside every facet (quadratic: the smaller clouds only)
      for (std::size_t f = 0; f < seeded.triangles().size(); ++f)
        for (const auto& p : pts) ASSERT_LE(seeded.normals()[f].dot(p) - seeded.offsets()[f], 1e-9);
    }
    // The neighbour table is consistent: each edge is shared with the triangle across it, reversed.
    for (std::size_t t = 0; t < seeded.triangles().size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const auto& a = seeded.triangles()[t];
        const auto& b = seeded.triangles()[seeded.neighbors()[t][k]];
        const int from = a[k], to = a[(k + 1) % 3];
        bool reversed = false;
        for (int j = 0; j < 3; ++j) reversed = reversed || (b[j] == to && b[(j + 1) % 3] == from);
        ASSERT_TRUE(reversed) << "trial " << trial << " triangle " << t << " edge " << k;
      }
  }
}

TEST(SeededHull, OriginOutsideIsLeftToQhull) {
  std::mt19937 rng(9);
  std::vector<Eigen::Vector3d> pts = cloud(1, 3000, rng);
  for (auto& p : pts) p.x() += 50.0;  // the origin is outside: the walk is undefined, the check fails
  ConvexHull3 scratch, seeded, plain;
  ASSERT_TRUE(seeded_hull(pts, 1e-9, scratch, seeded));
  EXPECT_TRUE(seeded.from_qhull());
  ASSERT_TRUE(plain.compute(pts, 1e-9));
  EXPECT_FALSE(plain.valid_around_origin(pts, 1e-9, 1e-7));
  EXPECT_EQ(seeded.vertices(), plain.vertices());
}

/// Points on the faces of a random convex polytope around the origin (flat walls), moved by `move` and back:
/// the rounding of that move leaves them off their planes by up to 1e-10 m, nearly coplanar.
std::vector<Eigen::Vector3d> walls(int n_planes, int per_plane, const Eigen::Vector3d& move,
                                   std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  for (int j = 0; j < n_planes; ++j) {
    const double x = g(rng), y = g(rng), z = g(rng);
    normals.push_back(Eigen::Vector3d(x, y, z).normalized());
    offsets.push_back(2.0 + 2.0 * (u(rng) + 1.0));
  }
  for (int j = 0; j < 6; ++j) {  // a 20 m cube bounds it
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    axis[j / 2] = j % 2 ? 1.0 : -1.0;
    normals.push_back(axis);
    offsets.push_back(10.0);
  }
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t j = 0; j < normals.size(); ++j) {
    const Eigen::Vector3d a = normals[j].unitOrthogonal(), b = normals[j].cross(a);
    for (int i = 0; i < per_plane; ++i) {
      const double s = u(rng), t = u(rng);
      const Eigen::Vector3d p = offsets[j] * normals[j] + 10.0 * (s * a + t * b);
      bool on_boundary = true;
      for (std::size_t m = 0; m < normals.size(); ++m)
        on_boundary = on_boundary && (m == j || normals[m].dot(p) <= offsets[m]);
      if (on_boundary) pts.push_back((p + move) - move);
    }
  }
  return pts;
}

// Found with clouds 1e6 m from the origin: the quickhull's tolerance decisions on such points can fold a new
// facet over its neighbour (inward normal, origin outside its plane). The check finds that; qhull then
// computes the hull.
TEST(SeededHull, NearlyCoplanarWallsGiveAConvexHull) {
  std::mt19937 rng(11);
  ConvexHull3 scratch, seeded, plain;
  int raw_invalid = 0, by_qhull = 0;
  double worst_all = 0.0;
  const int trials = 300;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::Vector3d move = trial % 2 ? Eigen::Vector3d(0.0, 0.0, 1e6) : Eigen::Vector3d(-1e6, 1e6, 1e6);
    const std::vector<Eigen::Vector3d> pts = walls(6 + trial % 10, 50 + trial % 400, move, rng);
    ASSERT_TRUE(plain.compute(pts, 1e-9));
    raw_invalid += plain.valid_around_origin(pts, 1e-9, 1e-7) ? 0 : 1;
    ASSERT_TRUE(seeded_hull(pts, 1e-9, scratch, seeded)) << "trial " << trial;
    by_qhull += seeded.from_qhull() ? 1 : 0;
    // Every point inside every facet, to 10 um: the local check lets concavities of 0.1 um pass, which can
    // add up over a wall of many nearly coplanar facets (4.1 um at most over 2000 such clouds).
    double worst = 0.0;
    for (std::size_t f = 0; f < seeded.triangles().size(); ++f) {
      ASSERT_GT(seeded.offsets()[f], 0.0) << "trial " << trial << ": the origin is outside facet " << f;
      for (const auto& p : pts) worst = std::max(worst, seeded.normals()[f].dot(p) - seeded.offsets()[f]);
    }
    worst_all = std::max(worst_all, worst);
    ASSERT_LE(worst, 1e-5) << "trial " << trial << (seeded.from_qhull() ? " (qhull)" : " (quickhull)");
  }
  // The case is a real one: the plain quickhull fails the check on many of these clouds.
  EXPECT_GT(raw_invalid, trials / 10);
  EXPECT_GE(by_qhull, raw_invalid / 2);
  std::printf("%d of %d clouds failed the check, %d hulls by qhull, worst point %.2g m outside\n",
              raw_invalid, trials, by_qhull, worst_all);
}

/// The cube [-1, 1]^3 with its top face z = 1 split by an apex P next to the diagonal a-c, `lever` from it
/// towards b and `rise` above the face: a sliver (a, P, c) beside the large triangle (a, c, d). Adopted with
/// the exact planes of its triangles.
bool sliver_cube(double lever, double rise, ConvexHull3& hull, std::vector<Eigen::Vector3d>& pts) {
  pts = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  const Eigen::Vector3d towards_b = Eigen::Vector3d(1, -1, 0).normalized();
  pts.push_back(Eigen::Vector3d(0, 0, 1 + rise) + lever * towards_b);  // P = 8
  const std::vector<std::array<int, 3>> triangles = {
      {0, 2, 1}, {0, 3, 2},             // bottom
      {0, 1, 5}, {0, 5, 4}, {1, 2, 6},  // sides
      {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4},
      {3, 4, 7}, {4, 5, 8}, {8, 5, 6}, {4, 8, 6},  // top: a = 4, b = 5, c = 6, d = 7; the sliver (a, P, c)
      {4, 6, 7}};
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  for (const auto& t : triangles) {
    const Eigen::Vector3d n = (pts[t[1]] - pts[t[0]]).cross(pts[t[2]] - pts[t[0]]).normalized();
    normals.push_back(n);
    offsets.push_back(n.dot(pts[t[0]]));
  }
  return hull.adopt(pts, triangles, normals, offsets);
}

// The 5-million-point room (docs/benchmarks.md): the quickhull's coplanar decision leaves a sliver whose apex
// is 3.4e-10 m above its large neighbour's plane, 0.28 mm from the shared edge; that neighbour's far vertex,
// 12 cm from the edge, is then 1.5e-7 m above the sliver's plane. Measured from the large facet's side only,
// the check failed and qhull took 80 s over the 1.8 million vertices. The same sliver, lever arms 1:700.
TEST(SeededHull, ToleranceSliverBesideALargeFacetPassesTheCheck) {
  ConvexHull3 hull;
  std::vector<Eigen::Vector3d> pts;
  ASSERT_TRUE(sliver_cube(2e-3, 5e-10, hull, pts));
  // The case is the one: the large facet's far vertex is beyond the 1e-7 m slack above the sliver's plane.
  const Eigen::Vector3d n = hull.normals()[12];
  EXPECT_GT(n.dot(pts[7]) - hull.offsets()[12], 1e-7);
  EXPECT_TRUE(hull.valid_around_origin(pts, 1e-9, 1e-7));
  // Not a loosening: a concavity beyond the quickhull's coplanar decision (2 tolerances at the apex) fails,
  // and so does a sliver whose lever arm ratio passes 1000 slacks (a fold of a thin facet), and a flat
  // sliver folded well over its neighbour.
  ASSERT_TRUE(sliver_cube(2e-3, 3e-9, hull, pts));
  EXPECT_FALSE(hull.valid_around_origin(pts, 1e-9, 1e-7));
  ASSERT_TRUE(sliver_cube(1e-7, 1.9e-9, hull, pts));
  EXPECT_FALSE(hull.valid_around_origin(pts, 1e-9, 1e-7));
  ASSERT_TRUE(sliver_cube(2e-3, 1e-4, hull, pts));
  EXPECT_FALSE(hull.valid_around_origin(pts, 1e-9, 1e-7));
}

TEST(SeededHull, QhullHullAdoptedWithItsNeighbours) {
  std::mt19937 rng(3);
  const std::vector<Eigen::Vector3d> pts = cloud(0, 2000, rng);
  ConvexHull3 adopted, plain;
  ASSERT_TRUE(qhull_hull(pts, adopted));
  ASSERT_TRUE(plain.compute(pts, 1e-9));
  EXPECT_TRUE(adopted.from_qhull());
  EXPECT_FALSE(plain.from_qhull());
  EXPECT_EQ(adopted.vertices(), plain.vertices());
  EXPECT_TRUE(adopted.valid_around_origin(pts, 1e-9, 1e-7));
  for (std::size_t t = 0; t < adopted.triangles().size(); ++t) {
    // The triangle's own plane agrees with qhull's facet plane.
    const auto& v = adopted.triangles()[t];
    const Eigen::Vector3d n = (pts[v[1]] - pts[v[0]]).cross(pts[v[2]] - pts[v[0]]).normalized();
    EXPECT_GT(n.dot(adopted.normals()[t]), 1.0 - 1e-9);
    for (int k = 0; k < 3; ++k) {
      const auto& w = adopted.triangles()[adopted.neighbors()[t][k]];
      bool reversed = false;
      for (int j = 0; j < 3; ++j) reversed = reversed || (w[j] == v[(k + 1) % 3] && w[(j + 1) % 3] == v[k]);
      ASSERT_TRUE(reversed) << "triangle " << t << " edge " << k;
    }
    // locate() finds the triangle from its centroid's direction, as for the quickhull's own result.
    EXPECT_EQ(adopted.locate((pts[v[0]] + pts[v[1]] + pts[v[2]]) / 3.0, 0), static_cast<int>(t));
  }
}

}  // namespace
}  // namespace topomap::polytope
