// The hull grown from a sample's hull against the plain quickhull and qhull: same vertices, same volume,
// every point inside, on clouds around the origin of several shapes and sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "polytope/convex_hull.hpp"
#include "polytope/qhull_hull.hpp"
#include "polytope/seeded_hull.hpp"

namespace topomap::polytope {
namespace {

double hull_volume(const std::vector<Eigen::Vector3d>& p, const std::vector<std::array<int, 3>>& triangles) {
  double v = 0.0;
  for (const auto& t : triangles) v += p[t[0]].dot(p[t[1]].cross(p[t[2]])) / 6.0;
  return v;
}

/// Shapes that stress the seed: a thin shell (most points are vertices), a ball (few are), a flat slab
/// (the seed's inscribed ball is small), and a shell with a dense cluster near the origin.
std::vector<Eigen::Vector3d> cloud(int shape, int n, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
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
  for (int trial = 0; trial < 60; ++trial) {
    const int shape = trial % 4, n = 150 + 83 * trial;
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

TEST(SeededHull, OriginOutsideFallsBackToThePlainHull) {
  std::mt19937 rng(9);
  std::vector<Eigen::Vector3d> pts = cloud(1, 3000, rng);
  for (auto& p : pts) p.x() += 50.0;  // the origin is outside: the walk is undefined, the plain hull is used
  ConvexHull3 scratch, seeded, plain;
  ASSERT_TRUE(seeded_hull(pts, 1e-9, scratch, seeded));
  ASSERT_TRUE(plain.compute(pts, 1e-9));
  EXPECT_EQ(seeded.vertices(), plain.vertices());
}

}  // namespace
}  // namespace topomap::polytope
