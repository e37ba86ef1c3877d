// Property tests of generate() over 10,000 random clouds: the guarantees of docs/algorithm.md.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "guarantees.hpp"
#include "polytope/polytope.hpp"
#include "random_clouds.hpp"

namespace topomap::polytope {
namespace {

TEST(GenerateProperties, TenThousandRandomCloudsKeepEveryGuarantee) {
  std::size_t repaired = 0, cases = 0;
  for (unsigned seed = 0; seed < 10000; ++seed) {
    const testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    const std::string what =
        "seed " + std::to_string(seed) + " (" + c.shape + ", " + std::to_string(c.points.size()) + " points)";
    Polytope poly;
    ASSERT_NO_THROW(poly = generate(c.points, c.query, c.options)) << what;
    expect_guarantees(poly, c, what);
    repaired += poly.counts.repaired_violations;
    ++cases;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GE(cases, 9900u);
  std::printf("random clouds: %zu cases, %zu violations found and repaired\n", cases, repaired);
}

TEST(GenerateProperties, LargeModeKeepsEveryGuaranteeAndNeverShrinks) {
  for (unsigned seed = 0; seed < 2000; ++seed) {
    testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    const std::string what = "seed " + std::to_string(seed) + " (" + c.shape + ", large)";
    const Polytope paper = generate(c.points, c.query, c.options);
    c.options.mode = Mode::large;
    Polytope large;
    ASSERT_NO_THROW(large = generate(c.points, c.query, c.options)) << what;
    expect_guarantees(large, c, what);
    EXPECT_GE(large.volume(), paper.volume() * (1.0 - 1e-12)) << what;
    if (::testing::Test::HasFailure()) break;
  }
}

// With star cells in both modes, large mode takes the relaxed polytope's shortcut (verified only when its
// unrepaired volume exceeds the rounds' result): it still never ends below the relaxed paper polytope.
TEST(GenerateProperties, LargeModeOnStarCellsNeverEndsBelowTheRelaxedPaperPolytope) {
  int relaxed_won = 0, cases = 0;
  for (unsigned seed = 0; seed < 600; ++seed) {
    testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    c.options.star_cells = 8;
    const std::string what = "seed " + std::to_string(seed) + " (" + c.shape + ", star cells 8)";
    const Polytope paper = generate(c.points, c.query, c.options);
    ASSERT_EQ(paper.counts.star_cells, 8u) << what;
    c.options.mode = Mode::large;
    Polytope large;
    ASSERT_NO_THROW(large = generate(c.points, c.query, c.options)) << what;
    expect_guarantees(large, c, what);
    EXPECT_GE(large.volume(), paper.volume() * (1.0 - 1e-12)) << what;
    relaxed_won += std::abs(large.volume() - paper.volume()) <= 1e-9 * paper.volume() ? 1 : 0;
    ++cases;
    if (::testing::Test::HasFailure()) break;
  }
  std::printf("%d cases, the relaxed paper polytope was large mode's result in %d\n", cases, relaxed_won);
  EXPECT_GT(relaxed_won, 0) << "the shortcut's other branch was not reached";
}

TEST(GenerateProperties, SameInputGivesTheSameOutput) {
  for (unsigned seed = 0; seed < 300; ++seed) {
    const testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    const Polytope a = generate(c.points, c.query, c.options);
    const Polytope b = generate(c.points, c.query, c.options);
    ASSERT_EQ(a.A, b.A) << "seed " << seed;
    ASSERT_EQ(a.b, b.b) << "seed " << seed;
    ASSERT_EQ(a.volume(), b.volume()) << "seed " << seed;
  }
}

TEST(GenerateProperties, StarPolytopeIsPointFree) {
  // Each star triangle with the query spans a tetrahedron that contains no point (paper, Sec. III-A).
  for (unsigned seed = 0; seed < 500; ++seed) {
    const testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    const Polytope poly = generate(c.points, c.query, c.options);
    for (const auto& t : poly.star_triangles) {
      const Eigen::Vector3d a = poly.position(poly.star_vertices[t[0]], c.points) - c.query;
      const Eigen::Vector3d b = poly.position(poly.star_vertices[t[1]], c.points) - c.query;
      const Eigen::Vector3d d = poly.position(poly.star_vertices[t[2]], c.points) - c.query;
      Eigen::Matrix3d m;
      m << a, b, d;
      if (std::abs(m.determinant()) < 1e-9) continue;
      const Eigen::Matrix3d inv = m.inverse();
      for (const auto& p : c.points) {
        if (!p.allFinite()) continue;
        const Eigen::Vector3d w =
            inv * (p - c.query);  // barycentric in the cone, inside when all > 0 and sum < 1
        ASSERT_FALSE(w.minCoeff() > 1e-6 && w.sum() < 1.0 - 1e-6) << "seed " << seed;
      }
    }
  }
}

}  // namespace
}  // namespace topomap::polytope
