// The corridor's plane reduction (polytope/corridor_reduce.hpp): dropping the planes no point needs alone
// and pushing the others out keeps every point out (brute force, 1e-9 m), keeps whatever the polytope held
// (it only grows), and on the benchmark maps removes most paper-mode planes while the volume grows.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "polytope/corridor.hpp"
#include "polytope/corridor_reduce.hpp"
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

TEST(CorridorReduce, FewerPlanesNoPointInsideAndThePolytopeOnlyGrows) {
  const std::vector<Vector3d> cloud = room();
  for (const Vector3d& seed : {Vector3d(3.0, 2.0, 1.5), Vector3d(2.9, 1.9, 0.8), Vector3d(3.2, 2.3, 2.0)}) {
    poly::Options options;
    options.box.min = seed - Vector3d(2.0, 2.0, 1.0);
    options.box.max = seed + Vector3d(2.0, 2.0, 1.0);
    std::vector<Vector3d> in_box;
    for (const Vector3d& x : cloud)
      if ((x.array() >= options.box.min.array()).all() && (x.array() <= options.box.max.array()).all())
        in_box.push_back(x);
    const poly::Polytope before = poly::generate(in_box, seed, options);
    ASSERT_EQ(strictly_inside(before, cloud), 0u);
    poly::Polytope after = before;
    poly::ConvexHull3 hull;
    poly::detail::ReductionStats stats;
    ASSERT_TRUE(poly::detail::reduce_planes(after, in_box, options.box, hull, &stats));
    EXPECT_LT(after.plane_count(), before.plane_count());
    EXPECT_EQ(stats.planes_before, static_cast<int>(before.plane_count()));
    EXPECT_EQ(stats.planes_after, static_cast<int>(after.plane_count()));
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

/// The box [0, 4]^3 as a polytope with the box's plane sources, and extra planes x <= d (facet sources).
poly::Polytope box_with(const std::vector<std::pair<Vector3d, double>>& extra, poly::Box& box) {
  box.min = Vector3d::Zero();
  box.max = Vector3d::Constant(4.0);
  poly::Polytope p;
  p.query = Vector3d(0.5, 2.0, 2.0);
  const auto m = static_cast<Eigen::Index>(6 + extra.size());
  p.A.setZero(m, 3);
  p.b.resize(m);
  for (int f = 0; f < 6; ++f) {
    p.A(f, f / 2) = f % 2 ? 1.0 : -1.0;
    p.b[f] = f % 2 ? 4.0 : 0.0;
    poly::PlaneSource s;
    s.box_face = f;
    p.plane_sources.push_back(s);
  }
  for (std::size_t k = 0; k < extra.size(); ++k) {
    p.A.row(static_cast<Eigen::Index>(6 + k)) = extra[k].first.normalized().transpose();
    p.b[static_cast<Eigen::Index>(6 + k)] = extra[k].second;
    poly::PlaneSource s;
    s.kind = poly::PlaneSource::Kind::facet;
    p.plane_sources.push_back(s);
  }
  return p;
}

TEST(CorridorReduce, DropsAPlaneAnotherCoversAndPushesTheOtherToItsPoint) {
  // Two planes, x <= 1 and a slightly tilted one, both keep out the one point (3, 2, 2): one is dropped,
  // the other pushed out until it touches the point. Nothing else is in the box.
  poly::Box box;
  const Vector3d tilted = Vector3d(1.0, 0.05, 0.0).normalized();
  poly::Polytope p = box_with({{Vector3d::UnitX(), 1.0}, {tilted, tilted.dot(Vector3d(1.2, 2.0, 2.0))}}, box);
  const std::vector<Vector3d> points = {{3.0, 2.0, 2.0}};
  poly::ConvexHull3 hull;
  poly::detail::ReductionStats stats;
  ASSERT_TRUE(poly::detail::reduce_planes(p, points, box, hull, &stats));
  EXPECT_EQ(stats.dropped, 1);
  EXPECT_EQ(stats.pushed, 1);
  EXPECT_EQ(p.plane_count(), 6u);  // five box faces and the pushed plane
  EXPECT_EQ(strictly_inside(p, points), 0u);
  // The plane left touches the point exactly: it lies on it.
  double nearest = 1e300;
  for (Eigen::Index r = 0; r < p.A.rows(); ++r)
    nearest = std::min(nearest, std::abs(p.A.row(r).dot(points[0]) - p.b[r]));
  EXPECT_LT(nearest, 1e-12);
  EXPECT_GT(p.volume(), 4.0 * 4.0 * 2.9);  // x <= ~3 instead of x <= 1
}

TEST(CorridorReduce, RefusesAPolytopeWithAPointInsideAndLeavesItUnchanged) {
  poly::Box box;
  poly::Polytope p = box_with({{Vector3d::UnitX(), 3.0}}, box);
  const std::vector<Vector3d> points = {{2.0, 2.0, 2.0}, {3.5, 1.0, 1.0}};  // the first strictly inside
  const poly::Polytope before = p;
  poly::ConvexHull3 hull;
  EXPECT_FALSE(poly::detail::reduce_planes(p, points, box, hull));
  EXPECT_EQ(p.A, before.A);
  EXPECT_EQ(p.b, before.b);
  // With nothing to drop or push (the plane touches its only point), also false and unchanged.
  poly::Polytope tight = box_with({{Vector3d::UnitX(), 3.5}}, box);
  const poly::Polytope tight_before = tight;
  EXPECT_FALSE(poly::detail::reduce_planes(tight, {{3.5, 1.0, 1.0}}, box, hull));
  EXPECT_EQ(tight.b, tight_before.b);
}

TEST(CorridorReduce, BenchmarkMapsFewerPlanesMoreVolumeInPaperMode) {
  TOPOMAP_REQUIRE_SHARED(dir, "bench/corridor");
  std::size_t planes[2] = {0, 0}, pieces[2] = {0, 0};
  double volume[2] = {0.0, 0.0};
  for (const int map : {1, 3, 5}) {
    const std::string m = std::to_string(map);
    const std::vector<Vector3d> cloud = topomap::io::read_xyz(dir + "/maps/map_" + m + ".xyz").points;
    const std::vector<Vector3d> path = topomap::io::read_xyz(dir + "/paths/map_" + m + ".txt").points;
    for (const int reduce : {0, 1}) {
      poly::CorridorOptions options;  // paper mode, box (2, 2, 1), margin 0
      options.reduce_planes = reduce == 1;
      const poly::Corridor c = poly::corridor(cloud, path, options);
      ASSERT_TRUE(c.path_covered);
      EXPECT_GT(c.min_overlap_depth, 0.0);
      planes[reduce] += c.planes;
      pieces[reduce] += c.pieces.size();
      volume[reduce] += c.volume_m3;
    }
  }
  // Measured: 2432 planes as generated, 1159 reduced; 10.0 and 12.6 m^3 per polytope.
  EXPECT_LT(static_cast<double>(planes[1]), 0.6 * static_cast<double>(planes[0]));
  EXPECT_GT(volume[1] / static_cast<double>(pieces[1]), 1.1 * volume[0] / static_cast<double>(pieces[0]));
}

}  // namespace
