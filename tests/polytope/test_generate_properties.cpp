// Property tests of generate() over 10,000 random clouds: the guarantees of docs/algorithm.md.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "polytope/polytope.hpp"
#include "random_clouds.hpp"

namespace topomap::polytope {
namespace {

constexpr double kInsideTolerance = 1e-9;

/// Largest violation of "some plane has a.p >= b - 1e-9" over the points, and how many violate.
std::size_t points_strictly_inside(const Polytope& poly, const std::vector<Eigen::Vector3d>& points) {
  std::size_t inside = 0;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    bool cut_off = false;
    for (Eigen::Index i = 0; i < poly.b.size() && !cut_off; ++i)
      cut_off = poly.A.row(i).dot(p) >= poly.b[i] - kInsideTolerance;
    inside += cut_off ? 0 : 1;
  }
  return inside;
}

void expect_guarantees(const Polytope& poly, const testing::RandomCase& c, const std::string& what) {
  ASSERT_GE(poly.b.size(), 4) << what;
  EXPECT_TRUE(poly.A.allFinite() && poly.b.allFinite()) << what;
  for (Eigen::Index i = 0; i < poly.A.rows(); ++i) EXPECT_NEAR(poly.A.row(i).norm(), 1.0, 1e-12) << what;
  EXPECT_EQ(points_strictly_inside(poly, c.points), 0u) << what;
  // The query is inside by at least the margin.
  const Eigen::VectorXd slack = poly.b - poly.A * c.query;
  EXPECT_GE(slack.minCoeff(), c.options.margin - 1e-12) << what;
  EXPECT_GT(slack.minCoeff(), 0.0) << what;
  // Bounded: inside the box, with finite vertices that satisfy every plane.
  ASSERT_GE(poly.vertices.size(), 4u) << what;
  for (const auto& v : poly.vertices) {
    EXPECT_TRUE(v.allFinite()) << what;
    EXPECT_TRUE(poly.contains(v, 1e-6)) << what;
    EXPECT_TRUE((v.array() >= c.options.box.min.array() - 1e-6).all()) << what;
    EXPECT_TRUE((v.array() <= c.options.box.max.array() + 1e-6).all()) << what;
  }
  // No redundant plane: each bounds a face of at least three vertices.
  ASSERT_EQ(poly.faces.size(), static_cast<std::size_t>(poly.b.size())) << what;
  for (const auto& face : poly.faces) EXPECT_GE(face.size(), 3u) << what;
  const Eigen::Vector3d extent = c.options.box.max - c.options.box.min;
  EXPECT_GT(poly.volume(), 0.0) << what;
  EXPECT_LE(poly.volume(), extent.prod() * (1.0 + 1e-9)) << what;
  EXPECT_TRUE(poly.contains(poly.interior_point)) << what;
  EXPECT_GE(poly.interior_depth, poly.query_depth - 1e-9) << what;
  EXPECT_NEAR(poly.query_depth, slack.minCoeff(), 1e-9) << what;
}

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
