// Every plane can be rebuilt from its PlaneSource, the input points, the box points and the query: what the
// mapping module does after the keyframe poses change.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "polytope/plane_rebuild.hpp"
#include "polytope/polytope.hpp"
#include "random_clouds.hpp"

namespace topomap::polytope {
namespace {

/// (normal, offset) of plane `source` rebuilt from points alone, input frame.
std::pair<Eigen::Vector3d, double> rebuild(const PlaneSource& source, const Polytope& poly,
                                           const std::vector<Eigen::Vector3d>& input,
                                           const Options& options) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (source.kind == PlaneSource::Kind::box) {  // no points: the box face itself
    const int axis = source.box_face / 2;
    const bool upper = source.box_face % 2 == 1;
    n[axis] = upper ? 1.0 : -1.0;
    return {n, upper ? options.box.max[axis] : -options.box.min[axis]};
  }
  const Eigen::Vector3d through = poly.position(source.offset_ref, input);
  switch (source.kind) {
    case PlaneSource::Kind::box:
      break;
    case PlaneSource::Kind::facet: {
      const Eigen::Vector3d a = poly.position(source.normal_refs[0], input);
      const Eigen::Vector3d b = poly.position(source.normal_refs[1], input);
      const Eigen::Vector3d c = poly.position(source.normal_refs[2], input);
      n = (b - a).cross(c - a).normalized();
      break;
    }
    case PlaneSource::Kind::axis:
      n[source.box_face / 2] = source.box_face % 2 ? 1.0 : -1.0;
      break;
    case PlaneSource::Kind::ray:
      n = (through - poly.query).normalized();
      break;
    case PlaneSource::Kind::fixed:
      n = source.fixed_normal;
      break;
  }
  const double offset = source.offset_at_margin ? n.dot(poly.query) + options.margin : n.dot(through);
  return {n, offset};
}

TEST(PlaneSources, EveryPlaneIsRebuiltFromItsPoints) {
  int planes = 0;
  for (unsigned seed = 0; seed < 600; ++seed) {
    testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    if (seed % 2) c.options.mode = Mode::large;
    const Polytope poly = generate(c.points, c.query, c.options);
    ASSERT_EQ(poly.plane_sources.size(), static_cast<std::size_t>(poly.b.size()));
    for (Eigen::Index i = 0; i < poly.b.size(); ++i) {
      const auto [n, offset] =
          rebuild(poly.plane_sources[static_cast<std::size_t>(i)], poly, c.points, c.options);
      EXPECT_LT((n - poly.A.row(i).transpose()).norm(), 1e-6) << "seed " << seed << " plane " << i;
      EXPECT_NEAR(offset, poly.b[i], 1e-6 * (1.0 + std::abs(poly.b[i]))) << "seed " << seed << " plane " << i;
      ++planes;
    }
    // Star vertices refer to input points or box points that exist.
    for (const PointRef& r : poly.star_vertices)
      ASSERT_LT(r.index, r.kind == PointRef::Kind::input ? c.points.size() : poly.box_points.size());
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(planes, 1000);
}

// The shared rule (polytope::rebuild_plane, which mapping::plane_world uses) gives the generator's planes
// too.
TEST(PlaneSources, RebuildPlaneGivesEveryGeneratedPlane) {
  int planes = 0;
  for (unsigned seed = 0; seed < 600; seed += 3) {
    testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    if (seed % 2) c.options.mode = Mode::large;
    const Polytope poly = generate(c.points, c.query, c.options);
    for (Eigen::Index i = 0; i < poly.b.size(); ++i) {
      const PlaneSource& source = poly.plane_sources[static_cast<std::size_t>(i)];
      PlacedPlaneSource placed;
      placed.kind = source.kind;
      placed.offset_at_margin = source.offset_at_margin;
      placed.normal =
          source.kind == PlaneSource::Kind::fixed ? source.fixed_normal : box_face_normal(source.box_face);
      const int axis = source.box_face / 2;
      placed.box_offset = source.box_face % 2 ? c.options.box.max[axis] : -c.options.box.min[axis];
      for (std::size_t k = 0; k < 3; ++k) placed.triangle[k] = poly.position(source.normal_refs[k], c.points);
      placed.through = poly.position(source.offset_ref, c.points);
      Eigen::Vector3d n;
      double offset = 0.0;
      ASSERT_EQ(rebuild_plane(placed, poly.query, c.options.margin, n, offset), RebuildStatus::ok);
      EXPECT_LT((n - poly.A.row(i).transpose()).norm(), 1e-6) << "seed " << seed << " plane " << i;
      EXPECT_NEAR(offset, poly.b[i], 1e-6 * (1.0 + std::abs(poly.b[i]))) << "seed " << seed << " plane " << i;
      ++planes;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(planes, 300);
}

TEST(PlaneSources, RebuildPlaneRefusesADegenerateTriangleAndARayAtTheQuery) {
  PlacedPlaneSource placed;
  placed.kind = PlaneSource::Kind::facet;
  placed.triangle = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(3, 0, 0)};
  Eigen::Vector3d n;
  double offset = 0.0;
  EXPECT_EQ(rebuild_plane(placed, Eigen::Vector3d::Zero(), 0.0, n, offset),
            RebuildStatus::degenerate_triangle);
  placed.kind = PlaneSource::Kind::ray;
  placed.through = Eigen::Vector3d(0.5, 0.5, 0.5);
  EXPECT_EQ(rebuild_plane(placed, placed.through, 0.0, n, offset), RebuildStatus::ray_at_query);
  EXPECT_THROW(box_face_normal(6), std::out_of_range);
}

}  // namespace
}  // namespace topomap::polytope

namespace topomap::polytope {
namespace {

/// 20,000 points on the walls, floor and ceiling of a 16 x 16 x 4 m room and on four pillars, in random
/// order (consecutive points metres apart), query at the origin.
std::vector<Eigen::Vector3d> shuffled_room(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 20000; ++i) {
    const double a = 8.0 * u(rng), b = 8.0 * u(rng), h = 2.0 * u(rng), t = M_PI * u(rng);
    switch (i % 4) {
      case 0:  // a wall
        points.emplace_back(i % 8 ? 8.0 : -8.0, a, h);
        break;
      case 1:
        points.emplace_back(a, i % 8 == 1 ? 8.0 : -8.0, h);
        break;
      case 2:  // floor or ceiling
        points.emplace_back(a, b, i % 8 == 2 ? 2.0 : -2.0);
        break;
      default:  // a pillar of radius 0.4 m at (+-4, +-4)
        points.emplace_back((i % 16 < 8 ? 4.0 : -4.0) + 0.4 * std::cos(t),
                            (i % 32 < 16 ? 4.0 : -4.0) + 0.4 * std::sin(t), h);
    }
  }
  std::shuffle(points.begin(), points.end(), rng);
  return points;
}

// Large mode puts points in no spatial order into direction order first (polytope/generate_star.cpp): the
// planes still refer to the right input points, nothing is inside, and the polytope is the one of the same
// points given in a coherent order (by azimuth, which is left as it is).
TEST(PlaneSources, ReorderedPointsKeepTheirReferencesAndThePolytope) {
  for (unsigned seed : {1u, 2u}) {
    const std::vector<Eigen::Vector3d> points = shuffled_room(seed);
    Options options;
    options.mode = Mode::large;
    const Polytope poly = generate(points, Eigen::Vector3d::Zero(), options);
    EXPECT_EQ(poly.count_strictly_inside(points, 1e-9), 0u) << "seed " << seed;
    for (Eigen::Index i = 0; i < poly.b.size(); ++i) {
      const auto [n, offset] =
          rebuild(poly.plane_sources[static_cast<std::size_t>(i)], poly, points, options);
      EXPECT_LT((n - poly.A.row(i).transpose()).norm(), 1e-6) << "seed " << seed << " plane " << i;
      EXPECT_NEAR(offset, poly.b[i], 1e-6 * (1.0 + std::abs(poly.b[i]))) << "seed " << seed << " plane " << i;
    }
    std::vector<Eigen::Vector3d> by_azimuth = points;
    std::sort(by_azimuth.begin(), by_azimuth.end(), [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
      return std::atan2(p.y(), p.x()) < std::atan2(q.y(), q.x());
    });
    const Polytope coherent = generate(by_azimuth, Eigen::Vector3d::Zero(), options);
    EXPECT_NEAR(poly.volume(), coherent.volume(), 1e-9 * coherent.volume()) << "seed " << seed;
    EXPECT_EQ(poly.plane_count(), coherent.plane_count()) << "seed " << seed;
  }
}

}  // namespace
}  // namespace topomap::polytope
