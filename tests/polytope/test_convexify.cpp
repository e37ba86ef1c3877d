// The convexification's choice of plane (polytope/convexify.cpp): the volume of a tetrahedron clipped by a
// plane, and planes bound by a measured point but oriented by box virtual points (issue 16: the horizontal
// bottom plane at z = -0.5 m on every KITTI box-A scan).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "io/cloud_file.hpp"
#include "polytope/convexify.hpp"
#include "polytope/polytope.hpp"
#include "tests/support/random_vector.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::polytope {
namespace {

std::size_t strictly_inside(const Polytope& poly, const std::vector<Eigen::Vector3d>& points) {
  std::size_t n = 0;
  for (const auto& p : points)
    if (((poly.A * p - poly.b).array() < -1e-9).all()) ++n;
  return n;
}

/// Monte Carlo volume of {query + s a + t b + u c : s, t, u >= 0, s + t + u <= 1, n.x <= offset}.
double sampled_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& n, double offset, std::mt19937& rng, int samples) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int kept = 0, in_simplex = 0;
  for (int k = 0; k < samples; ++k) {
    double s = u(rng), t = u(rng), w = u(rng);
    if (s + t + w > 1.0) continue;  // uniform in the unit simplex by rejection
    ++in_simplex;
    kept += n.dot(s * a + t * b + w * c) <= offset ? 1 : 0;
  }
  return std::abs(a.dot(b.cross(c))) / 6.0 * kept / in_simplex;
}

TEST(ClippedTetraVolume, AgreesWithSamplingForEveryNumberOfVerticesCut) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  int cases_by_cut[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = testing::random_vector(coordinate, rng);
    const Eigen::Vector3d b = testing::random_vector(coordinate, rng);
    const Eigen::Vector3d c = testing::random_vector(coordinate, rng);
    Eigen::Vector3d n = testing::random_vector(coordinate, rng).normalized();
    double offset = std::uniform_real_distribution<double>(0.01, 3.0)(rng);
    if (trial % 4 == 3) {  // every fourth: towards the centroid, often in front of all three vertices
      n = (a + b + c).normalized();
      const double nearest = std::min({n.dot(a), n.dot(b), n.dot(c)});
      if (nearest > 0.02) offset = 0.5 * nearest;
    }
    const double whole = std::abs(a.dot(b.cross(c))) / 6.0;
    if (whole < 0.5) continue;
    const int cut = (n.dot(a) > offset) + (n.dot(b) > offset) + (n.dot(c) > offset);
    ++cases_by_cut[cut];
    const double exact = clipped_tetra_volume(a, b, c, n, offset);
    EXPECT_GE(exact, 0.0);
    EXPECT_LE(exact, whole * (1.0 + 1e-12));
    // The same for every order of the vertices.
    EXPECT_NEAR(clipped_tetra_volume(b, c, a, n, offset), exact, 1e-9 * whole);
    EXPECT_NEAR(clipped_tetra_volume(c, b, a, n, offset), exact, 1e-9 * whole);
    // 60,000 samples, about 10,000 in the simplex: a standard error under 0.5 % of the whole.
    EXPECT_NEAR(exact, sampled_volume(a, b, c, n, offset, rng, 60000), 0.025 * whole)
        << "trial " << trial << ", " << cut << " vertices beyond the plane";
  }
  for (int cut = 0; cut < 4; ++cut) EXPECT_GT(cases_by_cut[cut], 10) << cut << " vertices beyond";
}

TEST(ClippedTetraVolume, ExactCases) {
  const Eigen::Vector3d a(2, 0, 0), b(0, 2, 0), c(0, 0, 2);
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 1).normalized();
  const double whole = 8.0 / 6.0;
  EXPECT_DOUBLE_EQ(clipped_tetra_volume(a, b, c, n, 10.0), whole);
  // The plane x + y + z = 1 halves each edge from the query: 1/8 of the whole is kept.
  EXPECT_NEAR(clipped_tetra_volume(a, b, c, n, 1.0 / std::sqrt(3.0)), whole / 8.0, 1e-12);
  // The plane x = 1 cuts the corner at a: (1/2)^3 of the whole is cut off.
  EXPECT_NEAR(clipped_tetra_volume(a, b, c, Eigen::Vector3d::UnitX(), 1.0), whole * 7.0 / 8.0, 1e-12);
  // Two vertices beyond: b2 and c2 at z = 2, the plane z = 1.5. In barycentric weights z = 2 (w_b + w_c), and
  // w_b + w_c of a uniform point in a tetrahedron is Beta(2, 2): P(w_b + w_c <= 3/4) = 3 (3/4)^2 - 2 (3/4)^3.
  const Eigen::Vector3d b2(0, 2, 2), c2(0, 0, 2);
  const double kept_fraction = 3.0 * 0.5625 - 2.0 * 0.421875;
  EXPECT_NEAR(clipped_tetra_volume(a, b2, c2, Eigen::Vector3d::UnitZ(), 1.5), whole * kept_fraction, 1e-12);
  EXPECT_NEAR(clipped_tetra_volume(c2, a, b2, Eigen::Vector3d::UnitZ(), 1.5), whole * kept_fraction, 1e-12);
}

/// The KITTI situation in a synthetic scene: box [-10,10]^2 x [-1.5,1.5], walls at y = +-6, and one small
/// cluster of points 0.5 m below and 1.2 m beside the query (the sensor's own vehicle). Nothing below it:
/// the floor of the box is free everywhere else.
std::vector<Eigen::Vector3d> walls_and_cluster() {
  std::vector<Eigen::Vector3d> points;
  for (double x = -10.0; x <= 10.0; x += 0.25)
    for (double z = -1.5; z <= 1.5; z += 0.25) {
      points.emplace_back(x, 6.0, z);
      points.emplace_back(x, -6.0, z);
    }
  for (int k = 0; k < 5; ++k) points.emplace_back(-0.5 + 0.02 * k, -1.1 - 0.02 * k, -0.5 - 0.01 * k);
  return points;
}

TEST(Convexify, APointNearTheFloorDoesNotLowerTheWholeCeilingOfTheFloor) {
  Options options;
  options.box.min.z() = -1.5, options.box.max.z() = 1.5;
  const std::vector<Eigen::Vector3d> points = walls_and_cluster();
  const Polytope poly = generate(points, Eigen::Vector3d::Zero(), options);
  EXPECT_EQ(strictly_inside(poly, points), 0u);
  // A horizontal plane through the cluster (the paper's push of the box floor's facet) leaves out
  // everything below z = -0.5; a plane tilted away from the cluster keeps the floor ahead of the query.
  EXPECT_TRUE(poly.contains(Eigen::Vector3d(6.0, 2.0, -1.2))) << "volume " << poly.volume();
  // With the horizontal plane (main before issue 16): 405.9 m^3; with the tilted one 449.7 m^3.
  EXPECT_GT(poly.volume(), 430.0);
}

/// The star vertices of `poly` (query frame) from their references.
std::vector<Eigen::Vector3d> star_of(const Polytope& poly, const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> star;
  for (const PointRef& r : poly.star_vertices)
    star.push_back((r.kind == PointRef::Kind::input ? points[r.index] : poly.box_points[r.index]) -
                   poly.query);
  return star;
}

/// Each facet's triangle as its three star vertices (in the original order), sorted.
std::vector<std::array<int, 3>> triangles_of(const ConvexHull3& hull, const std::vector<int>& original) {
  std::vector<std::array<int, 3>> out;
  for (const auto& t : hull.triangles()) {
    std::array<int, 3> u{original[t[0]], original[t[1]], original[t[2]]};
    std::sort(u.begin(), u.end());
    out.push_back(u);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The distinct re-oriented planes (PlaneSource::Kind::fixed) as (normal, offset), sorted.
std::vector<std::array<double, 4>> reoriented(const Planes& planes) {
  std::vector<std::array<double, 4>> out;
  for (const Plane& p : planes)
    if (p.source.kind == PlaneSource::Kind::fixed) out.push_back({p.n.x(), p.n.y(), p.n.z(), p.offset});
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

TEST(Convexify, ReorientedPlanesDoNotDependOnHowTheHullTriangulatesAFace) {
  // The box faces are sampled on a grid and the walls' bottom rows lie on the box floor, so the hull's faces
  // there are many coplanar points, which the hull triangulates one way or another by rounding (a cloud far
  // from the origin, GenerateStress): the planes chosen for a face must be the same either way. Each star
  // vertex is moved by up to 6e-11 m per coordinate, the rounding of coordinates near 1e6 m.
  Options options;
  options.box.min.z() = -1.5, options.box.max.z() = 1.5;
  options.box_face_samples = 3;
  const std::vector<Eigen::Vector3d> points = walls_and_cluster();
  const Polytope poly = generate(points, Eigen::Vector3d::Zero(), options);
  const std::vector<Eigen::Vector3d> star = star_of(poly, points);
  std::vector<int> identity(star.size());
  for (std::size_t v = 0; v < star.size(); ++v) identity[v] = static_cast<int>(v);
  ConvexHull3 hull;
  const auto reference_planes = reoriented(convexify(star, poly.star_vertices, 1e-9, hull));
  const auto reference_triangles = triangles_of(hull, identity);
  ASSERT_FALSE(reference_planes.empty()) << "no face was re-oriented";
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-6e-11, 6e-11);
  int retriangulated = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Vector3d> perturbed;
    for (const Eigen::Vector3d& v : star) perturbed.push_back(v + testing::random_vector(jitter, rng));
    const auto planes = reoriented(convexify(perturbed, poly.star_vertices, 1e-9, hull));
    retriangulated += triangles_of(hull, identity) != reference_triangles ? 1 : 0;
    ASSERT_EQ(planes.size(), reference_planes.size()) << "trial " << trial;
    // The same planes up to the rounding (a different search path would differ by its steps, 0.025 or more).
    for (std::size_t i = 0; i < planes.size(); ++i)
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(planes[i][k], reference_planes[i][k], 1e-7) << "trial " << trial;
  }
  // The perturbations did triangulate the faces differently (else this test would show nothing).
  EXPECT_GT(retriangulated, 5);
}

TEST(Convexify, KittiBoxABottomPlanesFollowTheMeasuredPoints) {
  TOPOMAP_REQUIRE_SHARED(dir, "data/kitti/scans_6frames/velodyne");
  Options options;
  options.box.min.z() = -1.5, options.box.max.z() = 1.5;
  double total = 0.0;
  for (int frame = 0; frame < 6; ++frame) {
    char name[32];
    std::snprintf(name, sizeof name, "/%06d.bin", frame);
    std::vector<Eigen::Vector3d> points;
    for (const auto& p : io::read_kitti_bin(dir + name).points)
      if (p.norm() >= 0.5 && (p.array() >= options.box.min.array()).all() &&
          (p.array() <= options.box.max.array()).all())
        points.push_back(p);
    const Polytope poly = generate(points, Eigen::Vector3d::Zero(), options);
    EXPECT_EQ(strictly_inside(poly, points), 0u) << "scan " << frame;
    // No plane bound by an input point keeps the box floor's orientation (a normal of exactly -z).
    for (Eigen::Index i = 0; i < poly.b.size(); ++i) {
      const PlaneSource& s = poly.plane_sources[static_cast<std::size_t>(i)];
      if (s.kind == PlaneSource::Kind::box || s.offset_ref.kind == PointRef::Kind::box) continue;
      EXPECT_GT(poly.A(i, 2), -1.0 + 1e-6) << "scan " << frame << " plane " << i << " b " << poly.b[i];
    }
    total += poly.volume();
  }
  // Mean over the six scans: 304.2 m^3 with the box floor's orientation (main before issue 16), 384 after.
  EXPECT_GT(total / 6.0, 360.0);
}

}  // namespace
}  // namespace topomap::polytope
