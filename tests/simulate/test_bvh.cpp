// The BVH returns the nearest surface along a ray, and agrees with testing every triangle.
#include <gtest/gtest.h>

#include "tools/simulate/bvh.hpp"
#include "tools/simulate/patches.hpp"
#include "tools/simulate/rng.hpp"

namespace topomap::simulate {
namespace {

World two_boxes_behind_each_other() {
  World world;
  // Near box: front face at x = 10; far box: front face at x = 20, both across the ray along +x at z = 1.
  world.boxes.push_back(
      {SurfaceLabel::building, Eigen::Vector2d(12.0, 0.0), Eigen::Vector3d(4, 4, 5), 0.0, -1.0});
  world.boxes.push_back(
      {SurfaceLabel::car, Eigen::Vector2d(22.0, 0.0), Eigen::Vector3d(4, 10, 8), 0.0, -1.0});
  return world;
}

TEST(Bvh, RayHitsTheNearestOfTwoBoxes) {
  const Bvh bvh(triangulate(obstacle_patches(two_boxes_behind_each_other())));
  const auto hit = bvh.intersect(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 10.0, 1e-9);
  EXPECT_EQ(bvh.triangle(hit->triangle).label, SurfaceLabel::building);
  EXPECT_NEAR(std::abs(bvh.normal(hit->triangle).x()), 1.0, 1e-12);
}

TEST(Bvh, RayFromTheOtherSideHitsTheOtherBoxFirst) {
  const Bvh bvh(triangulate(obstacle_patches(two_boxes_behind_each_other())));
  const auto hit = bvh.intersect(Eigen::Vector3d(40, 0, 1), Eigen::Vector3d(-1, 0, 0), 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 16.0, 1e-9);  // far box's back face at x = 24
  EXPECT_EQ(bvh.triangle(hit->triangle).label, SurfaceLabel::car);
}

TEST(Bvh, MaxDistanceAndMissesGiveNoHit) {
  const Bvh bvh(triangulate(obstacle_patches(two_boxes_behind_each_other())));
  EXPECT_FALSE(bvh.intersect(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), 9.5).has_value());
  EXPECT_FALSE(bvh.intersect(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(-1, 0, 0), 100.0).has_value());
  EXPECT_FALSE(bvh.intersect(Eigen::Vector3d(0, 0, 20), Eigen::Vector3d(1, 0, 0), 100.0).has_value());
}

TEST(Bvh, AgreesWithBruteForceOnManyRandomRaysThroughAClutteredScene) {
  World world;
  Rng rng(7);
  for (int i = 0; i < 300; ++i) {
    world.boxes.push_back({SurfaceLabel::building,
                           Eigen::Vector2d(rng.uniform(-50, 50), rng.uniform(-50, 50)),
                           Eigen::Vector3d(rng.uniform(0.5, 8), rng.uniform(0.5, 8), rng.uniform(1, 15)),
                           rng.uniform(-3, 3), rng.uniform(-1, 0)});
  }
  for (int i = 0; i < 100; ++i) {
    world.trees.push_back({Eigen::Vector2d(rng.uniform(-50, 50), rng.uniform(-50, 50)), 0.2, 3.0, 2.0, 0.0});
  }
  const Bvh bvh(triangulate(obstacle_patches(world)));
  ASSERT_GT(bvh.node_count(), 100u);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d origin(rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(0, 10));
    const Eigen::Vector3d direction = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    const auto fast = bvh.intersect(origin, direction, 80.0);
    const auto slow = bvh.intersect_brute_force(origin, direction, 80.0);
    ASSERT_EQ(fast.has_value(), slow.has_value()) << "ray " << i;
    if (!fast) continue;
    ++hits;
    EXPECT_NEAR(fast->distance, slow->distance, 1e-9) << "ray " << i;
  }
  EXPECT_GT(hits, 1000);  // the comparison is about hits, not only about misses
}

TEST(Bvh, IcosphereVerticesLieOnTheUnitSphereAndFacesAreNotDegenerate) {
  const std::vector<Eigen::Vector3d> v = icosphere_triangles();
  ASSERT_EQ(v.size(), 240u);
  double nearest_face = 1.0;
  for (std::size_t i = 0; i < v.size(); i += 3) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[i + k].norm(), 1.0, 1e-12);
    const Eigen::Vector3d n = (v[i + 1] - v[i]).cross(v[i + 2] - v[i]);
    ASSERT_GT(n.norm(), 1e-3);
    EXPECT_GT(n.normalized().dot(v[i]), 0.0) << "face " << i / 3 << " points inward";
    nearest_face = std::min(nearest_face, std::abs(n.normalized().dot(v[i])));
  }
  // surface_samples.cpp treats points within 0.9 R of a crown's centre as inside it.
  EXPECT_GT(nearest_face, 0.9);
}

}  // namespace
}  // namespace topomap::simulate
