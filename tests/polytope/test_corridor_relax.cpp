// The corridor's polytopes relaxed (CorridorOptions::relax, Options::relax: each plane moved back out to
// the nearest point it alone keeps out, the planes no point needs alone dropped): every point stays out
// (brute force, 1e-9 m), whatever the polytope held stays inside (it only grows), and on the benchmark maps
// most paper-mode planes go while the volume per polytope grows. The relaxation's own cases: test_relax.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "polytope/corridor.hpp"
#include "polytope/polytope.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

namespace poly = topomap::polytope;
using Eigen::Vector3d;

std::size_t strictly_inside(const poly::Polytope& p, const std::vector<Vector3d>& points) {
  std::size_t inside = 0;
  for (const Vector3d& x : points) inside += ((p.A * x - p.b).array() < -1e-9).all() ? 1 : 0;
  return inside;
}

/// Points on the walls of a room [0, 6] x [0, 4] x [0, 3] (every 0.1 m) and on four square pillars, plus
/// scattered points: the kind of cloud whose walls give paper mode its many nearly coplanar faces.
std::vector<Vector3d> room() {
  std::vector<Vector3d> p;
  for (double a = 0.0; a <= 6.0 + 1e-9; a += 0.1)
    for (double c = 0.0; c <= 3.0 + 1e-9; c += 0.1) p.emplace_back(a, 0.0, c), p.emplace_back(a, 4.0, c);
  for (double b = 0.0; b <= 4.0 + 1e-9; b += 0.1)
    for (double c = 0.0; c <= 3.0 + 1e-9; c += 0.1) p.emplace_back(0.0, b, c), p.emplace_back(6.0, b, c);
  for (const Vector3d& centre :
       {Vector3d(1.5, 1.2, 0), Vector3d(4.2, 2.9, 0), Vector3d(4.6, 1.0, 0), Vector3d(1.8, 3.1, 0)})
    for (double c = 0.0; c <= 3.0 + 1e-9; c += 0.1)
      for (double t = -0.25; t <= 0.25 + 1e-9; t += 0.1) {
        p.push_back(centre + Vector3d(t, -0.25, c)), p.push_back(centre + Vector3d(t, 0.25, c));
        p.push_back(centre + Vector3d(-0.25, t, c)), p.push_back(centre + Vector3d(0.25, t, c));
      }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 60; ++k) {
    const Vector3d x(6.0 * u(rng), 4.0 * u(rng), 3.0 * u(rng));
    if ((x - Vector3d(3.0, 2.0, 1.5)).norm() > 0.8) p.push_back(x);
  }
  return p;
}

TEST(CorridorRelax, FewerPlanesNoPointInsideAndThePolytopeOnlyGrows) {
  const std::vector<Vector3d> cloud = room();
  for (const Vector3d& seed : {Vector3d(3.0, 2.0, 1.5), Vector3d(2.9, 1.9, 0.8), Vector3d(3.2, 2.3, 2.0)}) {
    poly::Options options;
    options.box.min = seed - Vector3d(2.0, 2.0, 1.0);
    options.box.max = seed + Vector3d(2.0, 2.0, 1.0);
    std::vector<Vector3d> in_box;
    for (const Vector3d& x : cloud)
      if ((x.array() >= options.box.min.array()).all() && (x.array() <= options.box.max.array()).all())
        in_box.push_back(x);
    options.relax = false;
    // The corridor's pieces: planes moved, not turned or split (those cut part of the polytope).
    options.turn = false, options.split = false;
    const poly::Polytope before = poly::generate(in_box, seed, options);
    ASSERT_EQ(strictly_inside(before, cloud), 0u);
    options.relax = true;
    const poly::Polytope after = poly::generate(in_box, seed, options);
    EXPECT_GT(after.counts.relaxed_planes, 0u);
    ASSERT_EQ(after.counts.repaired_violations, before.counts.repaired_violations) << "no repair took back";
    EXPECT_LT(after.plane_count(), before.plane_count());
    EXPECT_EQ(strictly_inside(after, cloud), 0u) << "every point of the cloud, not only those in the box";
    for (const Vector3d& v : before.vertices) EXPECT_TRUE(after.contains(v, 1e-9)) << "it only grows";
    EXPECT_GE(after.volume(), before.volume() - 1e-9);
    for (const Vector3d& v : after.vertices)  // inside the box
      EXPECT_TRUE((v.array() >= options.box.min.array() - 1e-9).all() &&
                  (v.array() <= options.box.max.array() + 1e-9).all());
    // Every row a unit normal, every face a face; the interior ball inside.
    ASSERT_EQ(after.faces.size(), after.plane_count());
    for (Eigen::Index r = 0; r < after.A.rows(); ++r) {
      EXPECT_NEAR(after.A.row(r).norm(), 1.0, 1e-12);
      EXPECT_GE(after.faces[static_cast<std::size_t>(r)].size(), 3u);
      EXPECT_GE(after.b[r] - after.A.row(r).dot(after.interior_point), after.interior_depth - 1e-9);
    }
    EXPECT_GE(after.interior_depth, before.interior_depth - 1e-9) << "the old inscribed ball is still inside";
    EXPECT_TRUE(after.contains(seed));
    EXPECT_GT(after.query_depth, 0.0);
  }
}

TEST(CorridorRelax, BenchmarkMapsFewerPlanesMoreVolumeInPaperMode) {
  TOPOMAP_REQUIRE_SHARED(dir, "bench/corridor");
  std::size_t planes[2] = {0, 0}, pieces[2] = {0, 0};
  double volume[2] = {0.0, 0.0};
  for (const int map : {1, 3, 5}) {
    const std::string m = std::to_string(map);
    const std::vector<Vector3d> cloud = topomap::io::read_xyz(dir + "/maps/map_" + m + ".xyz").points;
    const std::vector<Vector3d> path = topomap::io::read_xyz(dir + "/paths/map_" + m + ".txt").points;
    for (const int relax : {0, 1}) {
      poly::CorridorOptions options;  // paper mode, box (2, 2, 1), margin 0
      options.relax = relax == 1;
      const poly::Corridor c = poly::corridor(cloud, path, options);
      ASSERT_TRUE(c.path_covered);
      EXPECT_GT(c.min_overlap_depth, 0.0);
      planes[relax] += c.planes;
      pieces[relax] += c.pieces.size();
      volume[relax] += c.volume_m3;
    }
  }
  // Measured: 2540 planes as convexified, 862 relaxed; 11.77 and 13.39 m^3 per polytope.
  std::printf("planes %zu -> %zu, m^3 per polytope %.2f -> %.2f\n", planes[0], planes[1],
              volume[0] / static_cast<double>(pieces[0]), volume[1] / static_cast<double>(pieces[1]));
  EXPECT_LT(static_cast<double>(planes[1]), 0.6 * static_cast<double>(planes[0]));
  EXPECT_GT(volume[1] / static_cast<double>(pieces[1]), 1.1 * volume[0] / static_cast<double>(pieces[0]));
}

}  // namespace
