// The turning's volumes (polytope/clip_volume.hpp): a box clipped by planes, and the gain of replacing or
// dropping one, against the halfspace intersection's volumes.
#include <gtest/gtest.h>

#include <cstddef>
#include <limits>
#include <random>

#include "polytope/box.hpp"
#include "polytope/clip_volume.hpp"
#include "polytope/convex_hull.hpp"
#include "polytope/redundancy.hpp"

namespace topomap::polytope {
namespace {

using Eigen::Vector3d;

double intersection_volume(const Planes& planes) {
  ConvexHull3 hull;
  ReducedPolytope reduced;
  return remove_redundant(planes, Vector3d::Zero(), hull, reduced) ? reduced.volume_m3 : 0.0;
}

/// The six faces of a box of 8 x 6 x 3.5 m about the origin, then k random planes 0.5-3.5 m from it.
Planes random_planes(std::mt19937& rng, int k) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Box box;
  box.min = Vector3d(-3, -4, -2), box.max = Vector3d(5, 2, 1.5);
  Planes planes;
  for (int face = 0; face < 6; ++face) planes.push_back(box_plane(box, Vector3d::Zero(), face));
  for (int q = 0; q < k; ++q) {
    Plane p;
    p.n = Vector3d(u(rng), u(rng), u(rng)).normalized(), p.offset = 2.0 + 1.5 * u(rng);
    p.source.kind = PlaneSource::Kind::facet;
    planes.push_back(p);
  }
  return planes;
}

// Random planes; one of them replaced by a plane turned up to 30 degrees and moved out up to 2 m (the
// turning's candidates), or in (it may then cut everything).
TEST(PlaneSwapVolume, VolumesAndGainsAreTheIntersections) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const int k = 1 + trial % 16;
    const Planes planes = random_planes(rng, k);
    PlaneSwapVolume volumes;
    ASSERT_TRUE(volumes.assign(planes));
    EXPECT_NEAR(volumes.volume_m3(), intersection_volume(planes), 1e-9) << "trial " << trial;
    const std::size_t i = 6 + static_cast<std::size_t>(trial % k);
    Plane turned = planes[i];
    turned.n = (turned.n + 0.5 * Vector3d(u(rng), u(rng), u(rng))).normalized();
    turned.offset += trial % 4 == 0 ? -0.4 : 1.0 + u(rng);
    Planes replaced = planes;
    replaced[i] = turned;
    if (!(turned.offset > 0.0)) continue;
    EXPECT_NEAR(volumes.gain_m3(i, turned), intersection_volume(replaced) - intersection_volume(planes), 1e-9)
        << "trial " << trial;
    // Below a threshold the region gained alone is returned: at least the gain.
    EXPECT_GE(volumes.gain_m3(i, turned, 1e9),
              intersection_volume(replaced) - intersection_volume(planes) - 1e-9)
        << "trial " << trial;
    Plane dropped = planes[i];
    dropped.offset = std::numeric_limits<double>::infinity();
    Planes without = planes;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    EXPECT_NEAR(volumes.gain_m3(i, dropped), intersection_volume(without) - intersection_volume(planes), 1e-9)
        << "trial " << trial << ", dropped";
    volumes.replace(i, turned);
    EXPECT_NEAR(volumes.volume_m3(), intersection_volume(replaced), 1e-9) << "trial " << trial;
  }
}

// One plane replaced by one to four planes (the splitting's candidates), and by none.
TEST(PlaneSwapVolume, GainsOfSeveralPlanesAreTheIntersections) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const int k = 1 + trial % 12;
    const Planes planes = random_planes(rng, k);
    PlaneSwapVolume volumes;
    ASSERT_TRUE(volumes.assign(planes));
    const std::size_t i = 6 + static_cast<std::size_t>(trial % k);
    Planes added(static_cast<std::size_t>(trial % 5));  // 0: the plane dropped
    for (Plane& a : added) {
      a = planes[i];
      a.n = (a.n + 0.7 * Vector3d(u(rng), u(rng), u(rng))).normalized();
      a.offset = 0.5 + 3.0 * (0.5 + 0.5 * u(rng));
    }
    Planes replaced = planes;
    replaced.erase(replaced.begin() + static_cast<std::ptrdiff_t>(i));
    replaced.insert(replaced.end(), added.begin(), added.end());
    const double expected = intersection_volume(replaced) - intersection_volume(planes);
    EXPECT_NEAR(volumes.gain_m3(i, added), expected, 1e-9) << "trial " << trial << ", " << added.size();
    EXPECT_GE(volumes.gain_m3(i, added, 1e9), expected - 1e-9) << "trial " << trial;
    volumes.replace(i, added);
    EXPECT_NEAR(volumes.volume_m3(), intersection_volume(replaced), 1e-9) << "trial " << trial;
  }
}

TEST(PlaneSwapVolume, ABoxFaceMissingIsRefused) {
  Box box;
  box.min = Vector3d::Constant(-1.0), box.max = Vector3d::Constant(1.0);
  Planes planes;
  for (int face = 0; face < 5; ++face) planes.push_back(box_plane(box, Vector3d::Zero(), face));
  PlaneSwapVolume volumes;
  EXPECT_FALSE(volumes.assign(planes));
  EXPECT_EQ(volumes.volume_m3(), 0.0);
  planes.push_back(box_plane(box, Vector3d::Zero(), 5));
  ASSERT_TRUE(volumes.assign(planes));
  EXPECT_NEAR(volumes.volume_m3(), 8.0, 1e-12);
}

}  // namespace
}  // namespace topomap::polytope
