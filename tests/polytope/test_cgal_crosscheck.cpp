// Cross-check of redundancy removal and volume against CGAL's exact halfspace intersection
// (besides polytope/halfspace_intersection_exact.cpp, the exact fallback, and test_halfspace_intersection).
#include <gtest/gtest.h>

#include <CGAL/Convex_hull_3/dual/halfspace_intersection_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>

#include <random>

#include "polytope/convex_hull.hpp"
#include "polytope/halfspace_intersection.hpp"
#include "polytope/polytope.hpp"
#include "polytope/redundancy.hpp"
#include "random_clouds.hpp"
#include "tests/support/random_vector.hpp"

namespace topomap::polytope {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<K>;

struct ExactResult {
  std::size_t facets = 0;
  double volume = 0.0;
};

/// Exact intersection of {n_i.x <= b_i}; `inside` must be strictly inside every halfspace.
ExactResult exact_intersection(const Planes& planes, const Eigen::Vector3d& inside) {
  std::vector<K::Plane_3> cgal_planes;
  for (const Plane& p : planes) cgal_planes.emplace_back(p.n.x(), p.n.y(), p.n.z(), -p.offset);
  Polyhedron poly;
  const K::Point_3 origin(inside.x(), inside.y(), inside.z());
  CGAL::halfspace_intersection_3(cgal_planes.begin(), cgal_planes.end(), poly, boost::make_optional(origin));
  ExactResult result;
  result.facets = poly.size_of_facets();
  K::FT volume = 0;
  for (auto f = poly.facets_begin(); f != poly.facets_end(); ++f) {
    auto h = f->facet_begin();
    const K::Point_3 first = h->vertex()->point();
    ++h;
    for (auto next = std::next(h); next != f->facet_begin(); ++h, ++next)
      volume += CGAL::volume(origin, first, h->vertex()->point(), next->vertex()->point());
  }
  result.volume = CGAL::to_double(volume);
  return result;
}

Planes planes_of(const Polytope& poly) {
  Planes planes;
  for (Eigen::Index i = 0; i < poly.b.size(); ++i) {
    Plane p;
    p.n = poly.A.row(i).transpose();
    p.offset = poly.b[i];
    planes.push_back(p);
  }
  return planes;
}

TEST(CgalCrossCheck, GeneratedPolytopesHaveNoRedundantPlaneAndTheExactVolume) {
  const std::size_t fallbacks_before = exact_fallback_count();
  int checked = 0;
  for (unsigned seed = 0; seed < 400; seed += 2) {
    const testing::RandomCase c = testing::random_case(seed);
    if (!c.query_clear) continue;
    const Polytope poly = generate(c.points, c.query, c.options);
    const ExactResult exact = exact_intersection(planes_of(poly), c.query);
    EXPECT_EQ(exact.facets, poly.plane_count()) << "seed " << seed << " (" << c.shape << ")";
    EXPECT_NEAR(poly.volume(), exact.volume, 1e-9 * exact.volume + 1e-9) << "seed " << seed;
    ++checked;
  }
  EXPECT_GT(checked, 190);
  // Floating point alone was right on every generated polytope: the exact fallback never ran.
  EXPECT_EQ(exact_fallback_count(), fallbacks_before);
}

TEST(CgalCrossCheck, RedundancyRemovalKeepsExactlyTheFacetsOfTheIntersection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ConvexHull3 hull;
  for (int trial = 0; trial < 200; ++trial) {
    const testing::RandomCase c = testing::random_case(static_cast<unsigned>(1000 + trial));
    if (!c.query_clear) continue;
    const Polytope poly = generate(c.points, c.query, c.options);
    Planes planes = planes_of(poly);
    for (Plane& p : planes) p.offset -= p.n.dot(c.query);  // query frame
    const std::size_t facets = planes.size();
    // Redundant additions: outward-shifted copies, exact duplicates, and random planes beyond the vertices.
    for (std::size_t i = 0; i < facets; ++i) {
      Plane shifted = planes[i];
      shifted.offset += 0.1 + u(rng) * 0.05;
      planes.push_back(shifted);
      if (i % 3 == 0) planes.push_back(planes[i]);
    }
    for (int k = 0; k < 20; ++k) {
      Plane p;
      p.n = topomap::testing::random_vector(u, rng).normalized();
      double reach = 0.0;
      for (const auto& v : poly.vertices) reach = std::max(reach, p.n.dot(v - c.query));
      p.offset = reach + 0.01 + std::abs(u(rng));
      planes.push_back(p);
    }
    std::shuffle(planes.begin(), planes.end(), rng);
    ReducedPolytope reduced;
    ASSERT_TRUE(remove_redundant(planes, Eigen::Vector3d::Zero(), hull, reduced)) << "trial " << trial;
    ASSERT_EQ(reduced.faces.size(), reduced.kept.size());
    const ExactResult exact = exact_intersection(planes, Eigen::Vector3d::Zero());
    EXPECT_EQ(reduced.kept.size(), exact.facets) << "trial " << trial;
    EXPECT_EQ(reduced.kept.size(), facets) << "trial " << trial;
    EXPECT_NEAR(exact.volume, poly.volume(), 1e-9 * exact.volume) << "trial " << trial;
    EXPECT_NEAR(exact.volume, reduced.volume_m3, 1e-9 * exact.volume) << "trial " << trial;
  }
  EXPECT_EQ(exact_fallback_count(), 0u) << "the exact fallback ran on a generated polytope";
}

}  // namespace
}  // namespace topomap::polytope
