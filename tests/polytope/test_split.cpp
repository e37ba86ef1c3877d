// The splitting (polytope/split.hpp, Options::split): within the relaxation, a plane replaced by the planes
// tangent to an ellipsoid inside the polytope that keep out the points it alone keeps out, a split kept when
// it grows the polytope; every point stays outside some plane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "guarantees.hpp"
#include "polytope/box.hpp"
#include "polytope/convex_hull.hpp"
#include "polytope/polytope.hpp"
#include "polytope/redundancy.hpp"
#include "polytope/split.hpp"
#include "random_clouds.hpp"

namespace topomap::polytope {
namespace {

using Eigen::Vector3d;

constexpr double kTolerance_m = 1e-7;

struct Scene {
  Planes planes;
  std::vector<Vector3d> points;
  std::vector<PointRef> refs;
  std::vector<int> all;
  Ellipsoid ellipsoid;
};

Plane facet_plane(const Vector3d& n, double offset) {
  Plane p;
  p.n = n.normalized(), p.offset = offset;
  p.source.kind = PlaneSource::Kind::facet;
  return p;
}

// The end of a corridor along x (box 20 x 6 x 3.5 m about the query): the box floor keeps the floor's
// points out (z = -2, x >= 3); the ceiling's (z = 1, x >= 4) are kept out by x <= 4 alone, a plane across
// the corridor, as the convexification leaves one where the star polytope ends. The ellipsoid is inside the
// polytope, elongated along the corridor.
Scene corridor_end() {
  Scene s;
  Box box;
  box.min = Vector3d(-10, -3, -2), box.max = Vector3d(10, 3, 1.5);
  for (int face = 0; face < 6; ++face) s.planes.push_back(box_plane(box, Vector3d::Zero(), face));
  s.planes.push_back(facet_plane(Vector3d::UnitX(), 4.0));
  for (double x = 3.0; x <= 10.0; x += 0.5)
    for (double y = -2.5; y <= 2.5; y += 0.5) {
      s.points.emplace_back(x, y, -2.0);
      if (x >= 4.0) s.points.emplace_back(x, y, 1.0);
    }
  for (std::uint32_t i = 0; i < s.points.size(); ++i) {
    s.refs.push_back({PointRef::Kind::input, i});
    s.all.push_back(static_cast<int>(i));
  }
  s.ellipsoid.centre = Vector3d(-3.0, 0.0, -0.25);
  s.ellipsoid.L = Vector3d(6.5, 2.9, 1.6).asDiagonal();
  return s;
}

double volume_of(const Planes& planes) {
  ConvexHull3 hull;
  ReducedPolytope reduced;
  return remove_redundant(planes, Vector3d::Zero(), hull, reduced) ? reduced.volume_m3 : 0.0;
}

void expect_every_point_kept_out(const Scene& s) {
  for (const Vector3d& x : s.points) {
    bool kept_out = false;
    for (const Plane& p : s.planes) kept_out = kept_out || p.signed_distance(x) >= -kTolerance_m;
    EXPECT_TRUE(kept_out) << x.transpose();
  }
}

// The plane across the corridor becomes one sloping down along it over the ceiling's points: tangent to the
// ellipsoid at the ceiling point nearest in its metric, (4, 0, 1), normal L^-2 (o - c) / |.|.
TEST(SplitPlanes, ThePlaneAcrossACorridorSlopesOverItsCeiling) {
  Scene s = corridor_end();
  const double before = volume_of(s.planes);
  ASSERT_EQ(split_planes(s.planes, s.points, s.refs, s.all, s.ellipsoid, kTolerance_m, 0.0, 8), 1);
  ASSERT_EQ(s.planes.size(), 7u);
  const Plane& split = s.planes[6];
  const Vector3d expected = Vector3d(7.0 / (6.5 * 6.5), 0.0, 1.25 / (1.6 * 1.6)).normalized();
  EXPECT_NEAR((split.n - expected).norm(), 0.0, 1e-9) << split.n.transpose();
  EXPECT_NEAR(split.offset, expected.dot(Vector3d(4.0, 0.0, 1.0)), 1e-9);
  EXPECT_EQ(split.source.kind, PlaneSource::Kind::fixed);
  const double after = volume_of(s.planes);
  std::printf("corridor end: %.1f -> %.1f m^3\n", before, after);
  EXPECT_GT(after, before + 30.0);
  expect_every_point_kept_out(s);
}

// A patch low on the far wall (x = 9, z = -1.5) is kept out by x <= 4 alone too, and the sloping plane
// passes above it: a second tangent plane is needed. With at most one plane allowed nothing is split.
TEST(SplitPlanes, APlaneSplitsIntoTwoAndNotIntoMoreThanAllowed) {
  Scene s = corridor_end();
  for (double y = -0.5; y <= 0.5; y += 0.5) {
    s.points.emplace_back(9.0, y, -1.5);
    s.refs.push_back({PointRef::Kind::input, static_cast<std::uint32_t>(s.points.size() - 1)});
    s.all.push_back(static_cast<int>(s.points.size() - 1));
  }
  const Planes before = s.planes;
  EXPECT_EQ(split_planes(s.planes, s.points, s.refs, s.all, s.ellipsoid, kTolerance_m, 0.0, 1), 0);
  ASSERT_EQ(s.planes.size(), before.size());
  EXPECT_EQ(s.planes[6].n, before[6].n);
  ASSERT_EQ(split_planes(s.planes, s.points, s.refs, s.all, s.ellipsoid, kTolerance_m, 0.0, 8), 1);
  EXPECT_EQ(s.planes.size(), 8u);
  EXPECT_GT(volume_of(s.planes), volume_of(before));
  expect_every_point_kept_out(s);
}

// With a margin of 3.5 m the tangent plane (2.3 m from the query) is replaced by the ray plane through the
// ceiling point (4, 0, 1), which keeps the query sqrt(17) m inside and the other ceiling points out; it
// slopes along the corridor's floor further than x <= 4 and cuts less above.
TEST(SplitPlanes, WithinTheMarginARayPlane) {
  Scene s = corridor_end();
  const double before = volume_of(s.planes);
  ASSERT_EQ(split_planes(s.planes, s.points, s.refs, s.all, s.ellipsoid, kTolerance_m, 3.5, 8), 1);
  ASSERT_EQ(s.planes.size(), 7u);
  EXPECT_EQ(s.planes[6].source.kind, PlaneSource::Kind::ray);
  EXPECT_NEAR((s.planes[6].n - Vector3d(4.0, 0.0, 1.0).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.planes[6].offset, std::sqrt(17.0), 1e-12);
  EXPECT_GT(volume_of(s.planes), before);
  expect_every_point_kept_out(s);
}

TEST(SplitPlanes, NoSplitWithAPointInside) {
  Scene s = corridor_end();
  const Planes before = s.planes;
  s.points.emplace_back(0.0, 0.0, 0.0);
  s.refs.push_back({PointRef::Kind::input, static_cast<std::uint32_t>(s.points.size() - 1)});
  s.all.push_back(static_cast<int>(s.points.size() - 1));
  EXPECT_EQ(split_planes(s.planes, s.points, s.refs, s.all, s.ellipsoid, kTolerance_m, 0.0, 8), 0);
  ASSERT_EQ(s.planes.size(), before.size());
  EXPECT_EQ(s.planes[6].offset, before[6].offset);
}

// On the property cases: the guarantees hold with the splitting, and it grows some polytopes.
TEST(Split, PaperPolytopesKeepEveryGuarantee) {
  const StepEffect effect = step_effect_on_property_cases(
      150, [](Options& o, bool on) { o.split = on; },
      [](const Polytope& p) { return p.counts.split_planes; });
  std::printf("%d cases: splitting grew %d, shrank %d\n", effect.cases, effect.grown, effect.smaller);
  EXPECT_GT(effect.cases, 70);
  EXPECT_GT(effect.grown, 10);
  // Not guaranteed (a split round can let other points inside, and the next round then ends elsewhere):
  // seed 111, 2229.9 -> 2226.4 m^3 in two rounds. Far more grow than shrink.
  EXPECT_GT(effect.grown, 10 * effect.smaller);
}

}  // namespace
}  // namespace topomap::polytope
