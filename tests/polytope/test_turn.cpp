// The turning (polytope/turn.hpp, Options::turn): within the relaxation, planes turned to face the points
// they alone keep out, a turn kept when it grows the polytope; every point stays outside some plane.
#include <gtest/gtest.h>

#include <algorithm>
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
#include "polytope/turn.hpp"
#include "random_clouds.hpp"

namespace topomap::polytope {
namespace {

using Eigen::Vector3d;

Vector3d nearest_on_segment(const Vector3d& a, const Vector3d& b) {
  const Vector3d d = b - a;
  const double t = d.squaredNorm() > 0.0 ? std::clamp(-a.dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return a + t * d;
}

/// The point of triangle abc nearest the origin: its plane's foot when inside, else the nearest edge's.
Vector3d nearest_on_triangle(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a);
  Vector3d best = nearest_on_segment(a, b);
  for (const Vector3d& e : {nearest_on_segment(b, c), nearest_on_segment(c, a)})
    if (e.norm() < best.norm()) best = e;
  if (n.squaredNorm() < 1e-24) return best;
  const Vector3d foot = n * (a.dot(n) / n.squaredNorm());
  const bool inside = (b - a).cross(foot - a).dot(n) >= 0.0 && (c - b).cross(foot - b).dot(n) >= 0.0 &&
                      (a - c).cross(foot - c).dot(n) >= 0.0;
  return inside && foot.norm() < best.norm() ? foot : best;
}

// Wolfe's algorithm against every vertex, edge and triangle of random point sets away from the origin (in 3D
// the nearest point of a hull not holding the origin is on one of its triangles).
TEST(NearestPointOfHull, IsTheNearestPointOfEveryVertexEdgeAndTriangle) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    const Vector3d centre = Vector3d(3.0 + u(rng), u(rng), u(rng)) * (trial % 2 == 0 ? 1.0 : 10.0);
    std::vector<Vector3d> points(1 + trial % 12);
    for (Vector3d& p : points) p = centre + Vector3d(u(rng), u(rng), u(rng)) * (trial % 3 == 0 ? 0.1 : 1.5);
    if (trial % 5 == 0) points.push_back(points[0]);  // a repeated point
    double brute = points[0].norm();
    for (std::size_t i = 0; i < points.size(); ++i)
      for (std::size_t j = i; j < points.size(); ++j)
        for (std::size_t k = j; k < points.size(); ++k)
          brute = std::min(brute, nearest_on_triangle(points[i], points[j], points[k]).norm());
    const Vector3d x = nearest_point_of_hull(points);
    EXPECT_NEAR(x.norm(), brute, 1e-9) << "trial " << trial << ", " << points.size() << " points";
    for (const Vector3d& p : points)  // x is in the hull: no point is nearer along x's direction
      EXPECT_GE(p.dot(x), x.squaredNorm() - 1e-9) << "trial " << trial;
  }
}

Plane facet_plane(const Vector3d& n, double offset) {
  Plane p;
  p.n = n.normalized(), p.offset = offset;
  p.source.kind = PlaneSource::Kind::facet;
  return p;
}

struct Scene {
  Planes planes;
  std::vector<Vector3d> points;
  std::vector<PointRef> refs;
  std::vector<int> all;
};

// A cube of 10 m about the query; a wall patch at x = 3 (|y|, |z| <= 1) and floor points on the cube's
// floor. The tilted plane n = (1, 0, -1)/sqrt(2) keeps both out, as a convexified facet spanning a pillar's
// foot and the floor does; the floor's points are the floor plane's too.
Scene tilted_plane_scene() {
  Scene s;
  Box box;
  box.min = Vector3d::Constant(-5.0), box.max = Vector3d::Constant(5.0);
  for (int face = 0; face < 6; ++face) s.planes.push_back(box_plane(box, Vector3d::Zero(), face));
  for (double y = -1.0; y <= 1.0; y += 0.5)
    for (double z = -1.0; z <= 1.0; z += 0.5) s.points.emplace_back(3.0, y, z);
  for (double x = 3.0; x <= 5.0; x += 0.5) s.points.emplace_back(x, 0.0, -5.0);
  s.planes.push_back(facet_plane(Vector3d(1.0, 0.0, -1.0), 2.0 / std::sqrt(2.0)));  // through (3, y, 1)
  for (std::uint32_t i = 0; i < s.points.size(); ++i) {
    s.refs.push_back({PointRef::Kind::input, i});
    s.all.push_back(static_cast<int>(i));
  }
  return s;
}

double volume_of(const Planes& planes) {
  ConvexHull3 hull;
  ReducedPolytope reduced;
  return remove_redundant(planes, Vector3d::Zero(), hull, reduced) ? reduced.volume_m3 : 0.0;
}

TEST(TurnPlanes, ATiltedPlaneTurnsToFaceThePointsItAloneKeepsOut) {
  Scene s = tilted_plane_scene();
  const double before = volume_of(s.planes);
  ASSERT_EQ(turn_planes(s.planes, s.points, s.refs, s.all, 1e-8, 0.0), 1);
  const Plane& turned = s.planes[6];
  EXPECT_NEAR((turned.n - Vector3d::UnitX()).norm(), 0.0, 1e-9) << turned.n.transpose();
  EXPECT_NEAR(turned.offset, 3.0, 1e-9);
  EXPECT_EQ(turned.source.kind, PlaneSource::Kind::fixed);
  EXPECT_NEAR((turned.source.fixed_normal - turned.n).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.points[turned.source.offset_ref.index].x(), 3.0, 1e-12) << "through a wall point";
  EXPECT_GT(volume_of(s.planes), before + 50.0);
  for (const Vector3d& x : s.points) {
    bool kept_out = false;
    for (const Plane& p : s.planes) kept_out = kept_out || p.signed_distance(x) >= -1e-9;
    EXPECT_TRUE(kept_out) << x.transpose();
  }
}

// x <= 3 alone keeps out (3, 3, 0): its farthest plane is x + y <= 6, but x <= 3.2 (with x <= 3, keeping out
// (3.2, 0, 0)) bounds what that gains (the slab 3 < x < 3.2 below y = 6 - x, 15.8 m^3) below what it cuts
// (x + y > 6 for x < 3, 20 m^3 in the 10 m box): not turned. x <= 3.2 is then needed by no point, and goes.
TEST(TurnPlanes, ATurnThatShrinksThePolytopeIsNotMade) {
  Scene s;
  Box box;
  box.min = Vector3d::Constant(-5.0), box.max = Vector3d::Constant(5.0);
  for (int face = 0; face < 6; ++face) s.planes.push_back(box_plane(box, Vector3d::Zero(), face));
  s.planes.push_back(facet_plane(Vector3d::UnitX(), 3.0));
  s.planes.push_back(facet_plane(Vector3d::UnitX(), 3.2));
  s.points = {{3.0, 3.0, 0.0}, {3.2, 0.0, 0.0}};
  s.refs = {{PointRef::Kind::input, 0}, {PointRef::Kind::input, 1}};
  s.all = {0, 1};
  EXPECT_EQ(turn_planes(s.planes, s.points, s.refs, s.all, 1e-8, 0.0), 1);
  ASSERT_EQ(s.planes.size(), 7u);
  EXPECT_EQ(s.planes[6].n, Vector3d::UnitX());
  EXPECT_EQ(s.planes[6].offset, 3.0);
  EXPECT_EQ(s.planes[6].source.kind, PlaneSource::Kind::facet);
}

TEST(TurnPlanes, NoTurnWithinTheMarginNorWithAPointInside) {
  Scene s = tilted_plane_scene();
  const Planes before = s.planes;
  EXPECT_EQ(turn_planes(s.planes, s.points, s.refs, s.all, 1e-8, 3.5), 0) << "x <= 3 is within 3.5 m";
  s.points.emplace_back(0.0, 0.0, 0.0);
  s.refs.push_back({PointRef::Kind::input, static_cast<std::uint32_t>(s.points.size() - 1)});
  s.all.push_back(static_cast<int>(s.points.size() - 1));
  EXPECT_EQ(turn_planes(s.planes, s.points, s.refs, s.all, 1e-8, 0.0), 0);
  ASSERT_EQ(s.planes.size(), before.size());
  EXPECT_EQ(s.planes[6].n, before[6].n);
  EXPECT_EQ(s.planes[6].offset, before[6].offset);
}

// On the property cases: the guarantees hold with turning, it grows some polytopes and shrinks none.
TEST(Turn, PaperPolytopesKeepEveryGuarantee) {
  const StepEffect effect = step_effect_on_property_cases(
      150, [](Options& o, bool on) { o.turn = on, o.split = false; },
      [](const Polytope& p) { return p.counts.turned_planes; });
  std::printf("%d cases: turning grew %d, shrank %d\n", effect.cases, effect.grown, effect.smaller);
  EXPECT_GT(effect.cases, 70);
  EXPECT_GT(effect.grown, 10);
  // Not guaranteed (a turned round can let other points inside, whose repair shrinks), but never seen.
  EXPECT_EQ(effect.smaller, 0);
}

// The pillar room of test_relax: a pillar's foot raised the floor (the relaxation moved it back down); the
// planes the convexification tilted between the pillar and the floor or the walls turn.
TEST(Turn, ThePillarRoomGrowsAndStaysPointFree) {
  const std::vector<Vector3d> points = testing::pillar_room();
  Options options;
  options.box.min = Vector3d(-7, -7, -1.5), options.box.max = Vector3d(7, 7, 1.5);
  options.star_cells = 0;
  options.turn = false, options.split = false;
  const Polytope moved = generate(points, Vector3d::Zero(), options);
  options.turn = true;
  const Polytope turned = generate(points, Vector3d::Zero(), options);
  std::printf("pillar room: moved %.1f m^3, turned %.1f m^3 (%zu planes turned)\n", moved.volume(),
              turned.volume(), turned.counts.turned_planes);
  EXPECT_EQ(points_strictly_inside(turned, points), 0u);
  EXPECT_GT(turned.counts.turned_planes, 0u);
  EXPECT_GT(turned.volume(), moved.volume());
}

}  // namespace
}  // namespace topomap::polytope
