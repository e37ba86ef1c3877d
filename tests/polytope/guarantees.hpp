#pragma once
/// \file
/// The guarantees of generate() (docs/algorithm.md) as GoogleTest expectations, shared by the property and
/// stress tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "polytope/polytope.hpp"
#include "random_clouds.hpp"

namespace topomap::polytope {

constexpr double kInsideTolerance = 1e-9;

/// How many points violate "some plane has a.p >= b - 1e-9 m". The generator checks that in the query's
/// frame, where the coordinates are exact; A x <= b is in the cloud's, and evaluating a.p - b there rounds by
/// a few units in the last place of |p| (16 ulp allowed: 3.6e-9 m a million metres away, 1e-13 m near the
/// origin; soak seed 64505 at 1e6 m had two points 1.16e-9 m inside in the cloud's frame).
inline std::size_t points_strictly_inside(const Polytope& poly, const std::vector<Eigen::Vector3d>& points) {
  std::size_t inside = 0;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    const double rounding = 16.0 * 2.2e-16 * p.lpNorm<Eigen::Infinity>();
    bool cut_off = false;
    for (Eigen::Index i = 0; i < poly.b.size() && !cut_off; ++i)
      cut_off = poly.A.row(i).dot(p) >= poly.b[i] - kInsideTolerance - rounding;
    inside += cut_off ? 0 : 1;
  }
  return inside;
}

/// `rounding` (metres) allows for the rounding of b - A x evaluated at the query's coordinates (a few units
/// in the last place of |query|, 1e-12 m near the origin); the point-free check keeps its 1e-9 m.
inline void expect_guarantees(const Polytope& poly, const testing::RandomCase& c, const std::string& what) {
  const double rounding = std::max(1e-12, 16.0 * 2.2e-16 * c.query.lpNorm<Eigen::Infinity>());
  ASSERT_GE(poly.b.size(), 4) << what;
  EXPECT_TRUE(poly.A.allFinite() && poly.b.allFinite()) << what;
  for (Eigen::Index i = 0; i < poly.A.rows(); ++i) EXPECT_NEAR(poly.A.row(i).norm(), 1.0, 1e-12) << what;
  EXPECT_EQ(points_strictly_inside(poly, c.points), 0u) << what;
  // The query is inside by at least the margin.
  const Eigen::VectorXd slack = poly.b - poly.A * c.query;
  EXPECT_GE(slack.minCoeff(), c.options.margin - rounding) << what;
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
  EXPECT_NEAR(poly.query_depth, slack.minCoeff(), 1e-9 + rounding) << what;
}

/// How a step of the relaxation changed the property cases' polytopes.
struct StepEffect {
  int cases = 0, grown = 0, smaller = 0;  ///< volume changed by more than 1e-6 of it
};

/// Over property cases 0 to seeds - 1 (paper mode, relaxed): `set(options, on)` switches a step of the
/// relaxation off, then on. The guarantees hold with it; a polytope it changed nothing of (`changed(p)` == 0)
/// keeps its volume; the cases it grew or shrank are counted (the shrunk ones printed).
template <typename Set, typename Changed>
StepEffect step_effect_on_property_cases(unsigned seeds, Set set, Changed changed) {
  StepEffect effect;
  for (unsigned seed = 0; seed < seeds; ++seed) {
    const testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    ++effect.cases;
    Options options = c.options;
    options.mode = Mode::paper;
    options.relax = true;
    set(options, false);
    const Polytope off = generate(c.points, c.query, options);
    set(options, true);
    const Polytope on = generate(c.points, c.query, options);
    const std::string what = c.shape + " seed " + std::to_string(seed);
    expect_guarantees(on, c, what);
    effect.grown += on.volume() > off.volume() * (1.0 + 1e-6) ? 1 : 0;
    if (on.volume() < off.volume() * (1.0 - 1e-6)) {
      ++effect.smaller;
      std::printf("%s: %.3f -> %.3f m^3 (%zu relaxation rounds)\n", what.c_str(), off.volume(), on.volume(),
                  on.counts.relax_rounds);
    }
    if (changed(on) == 0) {
      EXPECT_NEAR(on.volume(), off.volume(), 1e-9 * off.volume()) << what;
    }
  }
  return effect;
}

}  // namespace topomap::polytope
