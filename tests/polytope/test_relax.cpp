// The relaxation (polytope/relax.hpp, Options::relax): planes moved back out where other planes keep their
// points out; every point stays outside some plane, the polytope only grows, the guarantees hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "guarantees.hpp"
#include "polytope/box.hpp"
#include "polytope/polytope.hpp"
#include "polytope/relax.hpp"
#include "random_clouds.hpp"

namespace topomap::polytope {
namespace {

Plane plane(const Eigen::Vector3d& n, double offset) {
  Plane p;
  p.n = n, p.offset = offset;
  p.source.kind = PlaneSource::Kind::facet;
  return p;
}

// Two planes that share a point: the nearer one moves out to the point it alone keeps out; the point they
// both kept out is then the other's alone and bounds how far that one moves. A plane no point needs goes.
TEST(RelaxPlanes, EachPlaneMovesToThePointItAloneKeepsOut) {
  Box box;
  box.min = Eigen::Vector3d::Constant(-2.0), box.max = Eigen::Vector3d::Constant(2.0);
  Planes planes;
  for (int face = 0; face < 6; ++face) planes.push_back(box_plane(box, Eigen::Vector3d::Zero(), face));
  planes.push_back(plane(Eigen::Vector3d::UnitX(), 0.5));  // 6: x <= 0.5
  planes.push_back(plane(Eigen::Vector3d::UnitY(), 1.0));  // 7: y <= 1
  planes.push_back(plane(Eigen::Vector3d::UnitZ(), 0.3));  // 8: z <= 0.3, keeps nothing out alone
  const std::vector<Eigen::Vector3d> points = {{0.5, 1.5, 0.0}, {1.5, 0.0, 0.0}, {0.5, 1.5, 0.5}};
  std::vector<PointRef> refs;
  for (std::uint32_t i = 0; i < points.size(); ++i) refs.push_back({PointRef::Kind::input, i});
  const std::vector<int> all = {0, 1, 2};
  EXPECT_EQ(relax_planes(planes, points, refs, all, 1e-9), 3);
  ASSERT_EQ(planes.size(), 8u) << "z <= 0.3 is dropped: its only point is kept out by y <= 1 too";
  EXPECT_DOUBLE_EQ(planes[6].offset, 1.5);
  EXPECT_EQ(planes[6].source.offset_ref.index, 1u);
  EXPECT_DOUBLE_EQ(planes[7].offset, 1.5);  // then the first point is kept out by it alone
  EXPECT_EQ(planes[7].source.offset_ref.index, 0u);
  for (const Eigen::Vector3d& x : points) {
    bool kept_out = false;
    for (const Plane& p : planes) kept_out = kept_out || p.signed_distance(x) >= -1e-9;
    EXPECT_TRUE(kept_out) << x.transpose();
  }
}

TEST(RelaxPlanes, APointInsideMovesNothing) {
  Planes planes = {plane(Eigen::Vector3d::UnitX(), 1.0), plane(-Eigen::Vector3d::UnitX(), 1.0)};
  const std::vector<Eigen::Vector3d> points = {{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
  const std::vector<PointRef> refs(2);
  EXPECT_EQ(relax_planes(planes, points, refs, {0, 1}, 1e-9), 0);
  EXPECT_DOUBLE_EQ(planes[0].offset, 1.0);
}

// On the property cases: the guarantees hold, the polytope holds the unrelaxed one's volume or more, and
// relaxing does grow some of them.
TEST(Relax, PaperPolytopesKeepEveryGuaranteeAndOnlyGrow) {
  int cases = 0, grown = 0;
  for (unsigned seed = 0; seed < 120; ++seed) {
    const testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    ++cases;
    Options options = c.options;
    options.mode = Mode::paper;
    options.relax = false;
    const Polytope pushed = generate(c.points, c.query, options);
    options.relax = true;
    const Polytope relaxed = generate(c.points, c.query, options);
    const std::string what = c.shape + " seed " + std::to_string(seed);
    expect_guarantees(relaxed, c, what);
    if (relaxed.counts.repaired_violations == pushed.counts.repaired_violations) {
      EXPECT_GE(relaxed.volume(), pushed.volume() * (1.0 - 1e-9)) << what;
    }
    grown += relaxed.volume() > pushed.volume() * (1.0 + 1e-6) ? 1 : 0;
  }
  EXPECT_GT(cases, 60);
  EXPECT_GT(grown, 5);
}

// The same cloud a million metres away gives the same relaxed polytope (up to the coordinates' rounding).
// A plane whose nearest lone point is on it "moved" by the rounding (1e-10 m) and recounted its points on a
// decision of that size (seed 299: 237.20 against 237.48 m^3); moves within the tolerance are not made.
// Not the integer grid (coplanar flipped points triangulated by rounding, as in GenerateStress). Over seeds
// 0-1499 one case still differs, seed 938 (a flat cloud, 54.883 against 54.887 m^3): two of its points lie
// on a plane, 3e-13 m inside it here and 1.01e-9 m there, across the 1e-9 m tolerance of "kept out".
TEST(Relax, CloudsAMillionMetresAwayGiveTheSamePolytope) {
  const Eigen::Vector3d offsets[] = {{1e6, 0.0, 0.0}, {-1e6, 1e6, -1e6}, {0.0, 0.0, 1e6}};
  int compared = 0;
  for (unsigned seed = 0; seed < 500; ++seed) {
    testing::RandomCase here = testing::random_case(seed);
    if (!here.query_clear || here.shape == "grid") continue;
    here.options.relax = true;
    const Polytope reference = generate(here.points, here.query, here.options);
    for (const Eigen::Vector3d& offset : offsets) {
      testing::RandomCase c = here;
      for (Eigen::Vector3d& p : c.points) p += offset;
      c.query += offset, c.options.box.min += offset, c.options.box.max += offset;
      const Polytope moved = generate(c.points, c.query, c.options);
      EXPECT_NEAR(moved.volume(), reference.volume(), 1e-6 * reference.volume() + 1e-6)
          << c.shape << " seed " << seed << " moved by " << offset.transpose();
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

// Soak seeds 11288 and 21602 (flat clouds) moved 1e6 m: the rounding tilts a plane through a binding point,
// and the cloud's points 10 m along it come 1e-9 to 1.02e-8 m inside. With a tolerance of 1e-8 m, in 11288
// one of them started another round against more points (348.28 against 354.97 m^3), in 21602 the moves
// themselves differed (308.64 against 311.05). The relaxation's tolerance is now 1e-7 m.
TEST(Relax, AFlatCloudsRoundingDecidesNoMoveAndNoRound) {
  const std::pair<unsigned, Eigen::Vector3d> cases[] = {{11288u, {1e6, 0.0, 0.0}},
                                                        {21602u, {-1e6, 1e6, -1e6}}};
  for (const auto& [seed, offset] : cases) {
    testing::RandomCase c = testing::random_case(seed);
    ASSERT_TRUE(c.query_clear);
    ASSERT_EQ(c.shape, "planes");
    const Polytope reference = generate(c.points, c.query, c.options);
    for (Eigen::Vector3d& p : c.points) p += offset;
    c.query += offset, c.options.box.min += offset, c.options.box.max += offset;
    const Polytope moved = generate(c.points, c.query, c.options);
    EXPECT_EQ(moved.counts.relax_rounds, reference.counts.relax_rounds) << "seed " << seed;
    EXPECT_NEAR(moved.volume(), reference.volume(), 1e-6 * reference.volume()) << "seed " << seed;
    expect_guarantees(moved, c, "seed " + std::to_string(seed) + " moved 1e6 m");
  }
}

// The case that motivates it: a pillar beside the query, seen from floor to ceiling. Its foot, below the
// star hull's floor facets' cones' edge, pushes the floor plane up to it; the planes pushed to the pillar's
// face keep it out already, and the floor goes back down.
TEST(Relax, APillarsFootNoLongerRaisesTheFloor) {
  const std::vector<Eigen::Vector3d> points = testing::pillar_room();
  Options options;
  options.box.min = Eigen::Vector3d(-7, -7, -1.5), options.box.max = Eigen::Vector3d(7, 7, 1.5);
  options.star_cells = 0;
  options.relax = false;
  const Polytope pushed = generate(points, Eigen::Vector3d::Zero(), options);
  options.relax = true;
  const Polytope relaxed = generate(points, Eigen::Vector3d::Zero(), options);
  EXPECT_EQ(points_strictly_inside(relaxed, points), 0u);
  EXPECT_GT(relaxed.counts.relaxed_planes, 0u);
  std::printf("pillar room: pushed %.1f m^3, relaxed %.1f m^3\n", pushed.volume(), relaxed.volume());
  EXPECT_GT(relaxed.volume(), 1.1 * pushed.volume())
      << "pushed " << pushed.volume() << " m^3, relaxed " << relaxed.volume() << " m^3";
  // The relaxed polytope's lowest vertex is on the floor, below the pillar's foot's push.
  double lowest = 0.0;
  for (const Eigen::Vector3d& v : relaxed.vertices) lowest = std::min(lowest, v.z());
  EXPECT_LT(lowest, -0.99);
}

}  // namespace
}  // namespace topomap::polytope
