// The union volume of a map's polytopes: exact on boxes whose union is known by hand, within a stated
// statistical tolerance of an independent Monte Carlo count on random overlapping polytopes, and equal (to
// 1e-9 m^3 per cubic metre) to CGAL's union of the polytopes' meshes by exact corefinement.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mapping/geometry/map_geometry_mesh.hpp"
#include "mapping/geometry/union_volume.hpp"
#include "tests/support/cgal_union.hpp"

namespace topomap::mapping {
namespace {

/// A polytope with its derived fields (volume, bounding box) filled from its halfspaces.
MapPolytope polytope_of(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b, PolytopeId id) {
  MapPolytope p;
  p.id = id;
  p.A_world = A;
  p.b_world = b;
  const HalfspaceMesh mesh = mesh_of_halfspaces(A, b);
  EXPECT_TRUE(mesh.ok) << mesh.problem;
  p.volume_m3 = mesh.volume;
  p.vertices_world = mesh.vertices;
  p.aabb_min = p.aabb_max = mesh.vertices.front();
  for (const auto& v : mesh.vertices) {
    p.aabb_min = p.aabb_min.cwiseMin(v);
    p.aabb_max = p.aabb_max.cwiseMax(v);
  }
  return p;
}

MapPolytope box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, PolytopeId id) {
  Eigen::MatrixX3d A(6, 3);
  Eigen::VectorXd b(6);
  A << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  b << hi.x(), -lo.x(), hi.y(), -lo.y(), hi.z(), -lo.z();
  return polytope_of(A, b, id);
}

TEST(UnionVolume, DisjointPolytopesSumTheirVolumes) {
  const std::vector<MapPolytope> map{box({0, 0, 0}, {1, 1, 1}, 0), box({2, 0, 0}, {3, 2, 1}, 1)};
  const UnionVolume u = union_volume(map);
  EXPECT_NEAR(u.volume_m3, 3.0, 1e-9);
  EXPECT_EQ(u.overlapping_pairs, 0u);
}

TEST(UnionVolume, OverlapsCountOnceForBoxesKnownByHand) {
  // Three 2 m cubes shifted by 1 m along x, then one inside another: union 2 x 2 x 4 = 16 m^3.
  const std::vector<MapPolytope> map{box({0, 0, 0}, {2, 2, 2}, 0), box({1, 0, 0}, {3, 2, 2}, 1),
                                     box({2, 0, 0}, {4, 2, 2}, 2), box({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}, 3)};
  const UnionVolume u = union_volume(map);
  EXPECT_NEAR(u.sum_m3, 25.0, 1e-9);
  EXPECT_NEAR(u.volume_m3, 16.0, 1e-9);
  EXPECT_EQ(u.overlapping_pairs, 4u);  // 0-1, 1-2, 0-3, 1-3; 0-2 only touch at x = 2
}

TEST(UnionVolume, IdenticalPolytopesCountOnce) {
  const std::vector<MapPolytope> map{box({0, 0, 0}, {1, 2, 3}, 0), box({0, 0, 0}, {1, 2, 3}, 1)};
  EXPECT_NEAR(union_volume(map).volume_m3, 6.0, 1e-9);
}

/// A random polytope around `centre`: 20 halfspaces with random unit normals at 1..3 m.
MapPolytope random_polytope(const Eigen::Vector3d& centre, std::mt19937& rng, PolytopeId id) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> reach(1.0, 3.0);
  Eigen::MatrixX3d A(20, 3);
  Eigen::VectorXd b(20);
  for (int k = 0; k < 20; ++k) {
    Eigen::Vector3d n(normal(rng), normal(rng), normal(rng));
    n.normalize();
    A.row(k) = n.transpose();
    b(k) = n.dot(centre) + reach(rng);
  }
  return polytope_of(A, b, id);
}

TEST(UnionVolume, AgreesWithAMonteCarloCountOnRandomOverlappingPolytopes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> spread(0.0, 4.0);
  std::vector<MapPolytope> map;
  for (PolytopeId id = 0; id < 12; ++id)
    map.push_back(random_polytope({spread(rng), spread(rng), spread(rng)}, rng, id));
  const UnionVolume u = union_volume(map);
  EXPECT_GT(u.overlapping_pairs, 20u);
  EXPECT_LT(u.volume_m3, 0.8 * u.sum_m3);  // the overlaps are large: a sum would be far off

  Eigen::Vector3d lo = map[0].aabb_min, hi = map[0].aabb_max;
  for (const auto& p : map) {
    lo = lo.cwiseMin(p.aabb_min);
    hi = hi.cwiseMax(p.aabb_max);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int samples = 400000;
  int inside = 0;
  for (int s = 0; s < samples; ++s) {
    const Eigen::Vector3d x = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    for (const auto& p : map) {
      if (p.contains(x)) {
        ++inside;
        break;
      }
    }
  }
  const double box_volume = (hi - lo).prod();
  const double fraction = static_cast<double>(inside) / samples;
  const double estimate = fraction * box_volume;
  const double sigma = std::sqrt(fraction * (1.0 - fraction) / samples) * box_volume;
  EXPECT_NEAR(u.volume_m3, estimate, 5.0 * sigma) << "sigma " << sigma << " m^3";
}

TEST(UnionVolume, EqualsCgalsExactCorefinementUnion) {
  for (unsigned seed : {7u, 8u, 9u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> spread(0.0, 4.0);
    std::vector<MapPolytope> map;
    for (PolytopeId id = 0; id < 10; ++id)
      map.push_back(random_polytope({spread(rng), spread(rng), spread(rng)}, rng, id));
    map.push_back(box({0.5, 0.5, 0.5}, {2.5, 2.5, 2.5}, 10));  // faces coplanar with the next box's
    map.push_back(box({2.5, 0.5, 0.5}, {3.5, 2.5, 2.5}, 11));
    const UnionVolume u = union_volume(map);
    ASSERT_GT(u.overlapping_pairs, 10u) << "seed " << seed;
    // Both measure the same floating-point meshes: they differ by rounding, and by the pieces thinner than
    // kUnionPieceDepth that union_volume leaves out.
    EXPECT_NEAR(u.volume_m3, testing::cgal_union_volume_m3(map), 1e-9 * u.sum_m3) << "seed " << seed;
  }
}

}  // namespace
}  // namespace topomap::mapping
