// generate() under stress: the random clouds of the property test moved 1e6 m from the origin, 1e5 points
// packed into one centimetre, and queries on or next to the box boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>

#include "guarantees.hpp"
#include "polytope/polytope.hpp"
#include "random_clouds.hpp"
#include "tests/support/random_vector.hpp"

namespace topomap::polytope {
namespace {

/// Case `seed` of the property test, translated by `offset` (points, query and box).
testing::RandomCase moved(unsigned seed, const Eigen::Vector3d& offset) {
  testing::RandomCase c = testing::random_case(seed);
  for (auto& p : c.points) p += offset;
  c.query += offset;
  c.options.box.min += offset;
  c.options.box.max += offset;
  return c;
}

// Nearly flat clouds ("planes") are the hard case: moving them by 1e6 m perturbs them by the rounding of the
// coordinates (1.2e-10 m), and seeds 353, 938, 2324 and 2351 then made hull facets fold over their neighbours
// (now caught by ConvexHull3::valid_around_origin, and the hull recomputed by qhull). Every case is run at
// every offset; TOPOMAP_STRESS_SEEDS=60000 makes a longer soak (docs/reliability.md).
TEST(GenerateStress, CloudsAMillionMetresAwayKeepEveryGuarantee) {
  // At 1e6 m a double resolves 1.2e-10 m: the 1e-9 m point-free tolerance is a few units in the last place.
  const Eigen::Vector3d offsets[] = {{1e6, 0.0, 0.0}, {-1e6, 1e6, -1e6}, {0.0, 0.0, 1e6}};
  const char* soak = std::getenv("TOPOMAP_STRESS_SEEDS");
  const unsigned n_seeds = soak ? static_cast<unsigned>(std::stoul(soak)) : 1500u;
  // TOPOMAP_STRESS_FIRST_SEED resumes a soak after a known case (the test stops at its first failure).
  const char* first_seed = std::getenv("TOPOMAP_STRESS_FIRST_SEED");
  const unsigned first = first_seed ? static_cast<unsigned>(std::stoul(first_seed)) : 0u;
  std::size_t cases = 0;
  for (unsigned seed = first; seed < n_seeds; ++seed) {
    const testing::RandomCase here = testing::random_case(seed);
    if (!here.query_clear) continue;
    const Polytope reference = generate(here.points, here.query, here.options);
    for (const Eigen::Vector3d& offset : offsets) {
      const testing::RandomCase c = moved(seed, offset);
      if (!c.query_clear) continue;
      const std::string what = "seed " + std::to_string(seed) + " (" + c.shape + ") moved by " +
                               std::to_string(offset.x()) + "," + std::to_string(offset.y()) + "," +
                               std::to_string(offset.z());
      Polytope poly;
      ASSERT_NO_THROW(poly = generate(c.points, c.query, c.options)) << what;
      expect_guarantees(poly, c, what);
      // The same cloud at the origin gives the same polytope, up to rounding of the coordinates. Not on the
      // integer grid: its exactly coplanar flipped points give hull facets that are triangulated one way
      // or another by rounding, and each triangulation its own valid polytope (seed 17024: 337 and 421 m^3).
      if (c.shape != "grid") {
        EXPECT_NEAR(poly.volume(), reference.volume(), 1e-6 * reference.volume() + 1e-6) << what;
      }
      if (seed % 5 == 0) {  // the large mode too, on a fifth of the cases
        testing::RandomCase large = c;
        large.options.mode = Mode::large;
        ASSERT_NO_THROW(poly = generate(large.points, large.query, large.options)) << what << " large";
        expect_guarantees(poly, large, what + " large");
      }
      ++cases;
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GE(cases, 3 * 1400u * (n_seeds - std::min(first, n_seeds)) / 1500);
}

TEST(GenerateStress, HundredThousandPointsWithinOneCentimetre) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.005, 0.005);
  for (const Eigen::Vector3d& centre :
       {Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::Vector3d(0.06, 0.0, 0.0), Eigen::Vector3d(3.0, -1.0, 0.5)}) {
    testing::RandomCase c;
    for (int i = 0; i < 100000; ++i) c.points.push_back(centre + topomap::testing::random_vector(u, rng));
    for (int i = 0; i < 1000; ++i) c.points.push_back(centre);  // exact duplicates as well
    c.options.margin = 0.01;
    const std::string what = "cluster at " + std::to_string(centre.x());
    Polytope poly;
    ASSERT_NO_THROW(poly = generate(c.points, c.query, c.options)) << what;
    expect_guarantees(poly, c, what);
    // The cluster cuts off one side only: most of the box stays free.
    EXPECT_GT(poly.volume(), 0.3 * 8000.0) << what;
  }
}

TEST(GenerateStress, QueryOnTheBoxBoundaryIsAClearError) {
  Options options;  // box [-10, 10]^3
  const std::vector<Eigen::Vector3d> points = {{1.0, 2.0, 3.0}, {-4.0, 0.0, 0.0}};
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(10.0, 0.0, 0.0), Eigen::Vector3d(-10.0, -10.0, -10.0),
                                   Eigen::Vector3d(0.0, 10.0 + 1e-12, 0.0)}) {
    try {
      generate(points, q, options);
      ADD_FAILURE() << "no error for a query on the box boundary";
    } catch (const std::invalid_argument& e) {
      // On the boundary: 0 m inside, not more than the margin; beyond it: outside by how much (never a
      // negative depth "inside").
      const bool outside = q.y() > 10.0;
      EXPECT_NE(std::string(e.what()).find(outside ? "outside the box by 1" : "0 m inside the box"),
                std::string::npos)
          << e.what();
      EXPECT_EQ(std::string(e.what()).find(") is -"), std::string::npos) << e.what();
    }
  }
  options.margin = 0.5;  // inside the box, but by less than the margin
  EXPECT_THROW(generate(points, Eigen::Vector3d(9.7, 0.0, 0.0), options), std::invalid_argument);
}

TEST(GenerateStress, QueryJustInsideTheBoxBoundaryKeepsEveryGuarantee) {
  const char* soak = std::getenv("TOPOMAP_STRESS_SEEDS");  // the soak covers this case too
  const unsigned n_seeds = soak ? static_cast<unsigned>(std::stoul(soak)) : 1000u;
  std::size_t cases = 0;
  for (unsigned seed = 0; seed < n_seeds; ++seed) {
    testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear || c.options.margin > 0.0) continue;
    // Put the query a micrometre inside a face of the box, keeping it 5 cm from every point.
    const int axis = static_cast<int>(seed % 3);
    Eigen::Vector3d q = c.query;
    q[axis] = seed % 2 ? c.options.box.max[axis] - 1e-6 : c.options.box.min[axis] + 1e-6;
    bool clear = true;
    for (const auto& p : c.points) clear = clear && (p - q).norm() > 0.05;
    if (!clear) continue;
    c.query = q;
    const std::string what = "seed " + std::to_string(seed) + " (" + c.shape + ") query on face";
    Polytope poly;
    ASSERT_NO_THROW(poly = generate(c.points, c.query, c.options)) << what;
    expect_guarantees(poly, c, what);
    ++cases;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GE(cases, 200u);
}

}  // namespace
}  // namespace topomap::polytope
