// The own quickhull against qhull and against exact facts (containment, vertices, degenerate input).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "polytope/convex_hull.hpp"
#include "polytope/qhull_hull.hpp"
#include "tests/support/random_vector.hpp"

namespace topomap::polytope {
namespace {

std::vector<int> vertices_of(const std::vector<std::array<int, 3>>& triangles) {
  std::vector<int> v;
  for (const auto& t : triangles) v.insert(v.end(), t.begin(), t.end());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

double hull_volume(const std::vector<Eigen::Vector3d>& p, const std::vector<std::array<int, 3>>& triangles) {
  double v = 0.0;
  for (const auto& t : triangles) v += p[t[0]].dot(p[t[1]].cross(p[t[2]])) / 6.0;
  return v;
}

TEST(ConvexHull, MatchesQhullOnRandomCloudsInGeneralPosition) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  ConvexHull3 hull;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 4 + trial * 7;
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d v = topomap::testing::random_vector(g, rng);
      pts.emplace_back(v.x(), v.y(), trial % 2 ? v.z() : 3.0 * v.z());
    }
    ASSERT_TRUE(hull.compute(pts, 1e-12));
    std::vector<std::array<int, 3>> reference;
    ASSERT_TRUE(qhull_triangles(pts, reference));
    EXPECT_EQ(hull.vertices(), vertices_of(reference)) << "trial " << trial;
    EXPECT_NEAR(hull_volume(pts, hull.triangles()), hull_volume(pts, reference), 1e-9) << "trial " << trial;
    EXPECT_EQ(hull.skipped_points(), 0);
    // Every point on or inside every facet; every facet outward (its plane leaves the centroid inside).
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : pts) centroid += p / n;
    for (std::size_t f = 0; f < hull.triangles().size(); ++f) {
      EXPECT_LT(hull.normals()[f].dot(centroid), hull.offsets()[f]);
      for (const auto& p : pts) ASSERT_LE(hull.normals()[f].dot(p) - hull.offsets()[f], 1e-12);
    }
  }
}

TEST(ConvexHull, GridPointsWithManyCoplanarAndZeroCoordinatesGiveTheCube) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k) pts.emplace_back(i, j, k);
  ConvexHull3 hull;
  ASSERT_TRUE(hull.compute(pts, 1e-9));
  EXPECT_EQ(hull.vertices().size(), 8u);  // face and edge points are within tolerance: not vertices
  EXPECT_NEAR(hull_volume(pts, hull.triangles()), 64.0, 1e-9);
  // Euler: a triangulated sphere with V vertices has 2V - 4 triangles.
  EXPECT_EQ(hull.triangles().size(), 2 * hull.vertices().size() - 4);
}

TEST(ConvexHull, DuplicatesAreOneVertex) {
  std::vector<Eigen::Vector3d> pts;
  for (int copy = 0; copy < 5; ++copy)
    for (const auto& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                          Eigen::Vector3d(0, 0, 1)})
      pts.push_back(p);
  ConvexHull3 hull;
  ASSERT_TRUE(hull.compute(pts, 1e-9));
  EXPECT_EQ(hull.vertices().size(), 4u);
  EXPECT_EQ(hull.triangles().size(), 4u);
  EXPECT_NEAR(hull_volume(pts, hull.triangles()), 1.0 / 6.0, 1e-12);
}

TEST(ConvexHull, FlatOrTooFewPointsHaveNoHull) {
  ConvexHull3 hull;
  EXPECT_FALSE(
      hull.compute({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}, 1e-9));
  std::vector<Eigen::Vector3d> plane;
  for (int i = 0; i < 50; ++i) plane.emplace_back(i % 7, i / 7, 1e-12 * (i % 3));
  EXPECT_FALSE(hull.compute(plane, 1e-9));
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(i, 2 * i, 3 * i);
  EXPECT_FALSE(hull.compute(line, 1e-9));
}

}  // namespace
}  // namespace topomap::polytope
