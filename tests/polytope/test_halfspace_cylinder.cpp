// The build tests' cylindrical room (tests/tools/build_case.hpp room_scan) under the build's polytope options
// (mapping::MappingConfig's defaults): the generator's halfspace intersections take the floating-point path.
// Before the faces were walked on the dual hull's adjacency (and the check allowed for ill-conditioned
// vertices), the scan at the origin and the one 0.4 m along x each needed the exact fallback, 6-17 s each.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "polytope/deepest_point.hpp"
#include "polytope/halfspace_intersection.hpp"
#include "polytope/polytope.hpp"

namespace topomap::polytope {
namespace {

/// 1500 points on a cylinder of radius 6 m around the sensor, z in [-1.4, 1.4] m, seen from x = `shift` m
/// (the same points as build_case::room_scan, moved into the frame of a sensor `shift` m along x).
std::vector<Eigen::Vector3d> room_scan(double shift) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 1500; ++i) {
    const double a = 2.399963229728653 * i, z = -1.4 + 2.8 * i / 1499.0;  // golden angle, radians
    points.emplace_back(6.0 * std::cos(a) - shift, 6.0 * std::sin(a), z);
  }
  return points;
}

/// The build's polytope options (mapping::MappingConfig's defaults).
Options build_options() {
  Options options;
  options.box.min = Eigen::Vector3d(-10.0, -10.0, -1.5);
  options.box.max = Eigen::Vector3d(10.0, 10.0, 1.5);
  options.margin = 0.0;
  options.mode = Mode::paper;
  options.radius_factor = 3.5;
  return options;
}

TEST(HalfspaceCylinder, TheBuildTestsRoomTakesTheFloatingPointPath) {
  // Relaxed (the default) and not: without the relaxation the polytope keeps over 1000 nearly coplanar
  // planes, with it over 500 (it drops the planes that keep no point out alone).
  for (bool relax : {true, false}) {
    Options options = build_options();
    options.relax = relax;
    const std::size_t min_planes = relax ? 500 : 1000;
    for (double shift : {0.0, 0.2, 0.4}) {
      const std::string what = "shift " + std::to_string(shift) + " m, relax " + std::to_string(relax);
      const std::size_t before = exact_fallback_count();
      const auto start = std::chrono::steady_clock::now();
      const Polytope p = generate(room_scan(shift), Eigen::Vector3d::Zero(), options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_EQ(exact_fallback_count() - before, 0u) << what;
      EXPECT_GT(static_cast<std::size_t>(p.A.rows()), min_planes) << what;
      EXPECT_GT(p.volume_m3, 0.9 * 3.14159 * 36.0 * 2.8) << "the room's free space, " << what;
      EXPECT_LT(seconds, 5.0) << what << " (the exact fallback took 6-17 s)";
    }
  }
}

// The map's mesh of the same polytopes (mapping/geometry: A x <= b about its deepest point, no plane sources)
// takes the floating-point path too.
TEST(HalfspaceCylinder, TheMeshOfEachPolytopeTakesTheFloatingPointPath) {
  const Options options = build_options();
  for (double shift : {0.0, 0.2, 0.4}) {
    const Polytope p = generate(room_scan(shift), Eigen::Vector3d::Zero(), options);
    DeepestPointLp lp;
    const DeepestPoint deepest = lp.solve(p.A, p.b);
    ASSERT_TRUE(deepest.solved);
    HalfspaceIntersection mesh;
    const std::size_t before = exact_fallback_count();
    ASSERT_TRUE(intersect_halfspaces(p.A, p.b, deepest.point, mesh)) << mesh.problem;
    EXPECT_EQ(exact_fallback_count() - before, 0u) << "shift " << shift << " m";
    EXPECT_NEAR(mesh.volume_m3, p.volume_m3, 1e-6 * p.volume_m3) << "shift " << shift << " m";
    EXPECT_EQ(mesh.faces.size(), static_cast<std::size_t>(p.A.rows())) << "shift " << shift << " m";
  }
}

}  // namespace
}  // namespace topomap::polytope
