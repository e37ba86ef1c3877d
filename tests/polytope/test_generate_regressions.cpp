// The failure modes listed in ../shared/bench/polytope/README.md, bad input, and the benchmark scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include "polytope/polytope.hpp"
#include "tests/support/random_vector.hpp"

namespace topomap::polytope {
namespace {

std::size_t strictly_inside(const Polytope& poly, const std::vector<Eigen::Vector3d>& points) {
  std::size_t n = 0;
  for (const auto& p : points)
    if (p.allFinite() && ((poly.A * p - poly.b).array() < -1e-9).all()) ++n;
  return n;
}

std::vector<Eigen::Vector3d> uniform_cloud(int n, unsigned seed, double half) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-half, half);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) pts.push_back(topomap::testing::random_vector(u, rng));
  return pts;
}

TEST(Regressions, EmptyCloudGivesTheBox) {
  const Polytope poly = generate({}, Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(poly.plane_count(), 6u);
  EXPECT_NEAR(poly.volume(), 8000.0, 1e-6);
  for (const auto& s : poly.plane_sources) EXPECT_EQ(s.kind, PlaneSource::Kind::box);
  EXPECT_EQ(poly.vertices.size(), 8u);
}

TEST(Regressions, ObstacleAtTheQueryIsAClearError) {
  std::vector<Eigen::Vector3d> pts = uniform_cloud(100, 1, 9.0);
  pts.push_back(Eigen::Vector3d::Zero());
  try {
    generate(pts, Eigen::Vector3d::Zero());
    FAIL() << "no error for a point at the query";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("input point 100 is 0 m from the query"), std::string::npos)
        << e.what();
  }
  Options options;
  options.margin = 0.5;
  pts.back() = Eigen::Vector3d(0.3, 0.0, 0.0);
  EXPECT_THROW(generate(pts, Eigen::Vector3d::Zero(), options), std::invalid_argument);
}

TEST(Regressions, NonFinitePointsAreDroppedAndCounted) {
  std::vector<Eigen::Vector3d> pts = uniform_cloud(200, 2, 9.0);
  pts.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  pts.emplace_back(1.0, std::numeric_limits<double>::infinity(), 0.0);
  const Polytope poly = generate(pts, Eigen::Vector3d(0.05, 0.05, 0.05));
  EXPECT_EQ(poly.counts.dropped_nonfinite, 2u);
  EXPECT_TRUE(poly.A.allFinite() && poly.b.allFinite());
  EXPECT_EQ(strictly_inside(poly, pts), 0u);
}

TEST(Regressions, ObstacleWithExactZeroCoordinatesIsRespected) {
  // Points on the axes through the query (zero coordinates) must bound the polytope there.
  std::vector<Eigen::Vector3d> pts;
  for (double s : {-1.0, 1.0})
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      p[axis] = 0.5 * s;
      pts.push_back(p);
    }
  const Polytope poly = generate(pts, Eigen::Vector3d::Zero());
  EXPECT_EQ(strictly_inside(poly, pts), 0u);
  // Each point bounds the polytope along its axis: the ray from the query through it leaves the polytope
  // no farther than the point. (The star hull here is the box, pushed in to the six points; before issue 16
  // that gave the cube through them, volume 1. The convexification now tilts those planes, which box points
  // oriented, through the points: the polytope reaches between the axes, every point still on its boundary.)
  for (const Eigen::Vector3d& p : pts) {
    const Eigen::Vector3d d = p.normalized();
    double exit = std::numeric_limits<double>::infinity();  // metres from the query along d
    for (Eigen::Index i = 0; i < poly.b.size(); ++i)
      if (poly.A.row(i).dot(d) > 0.0) exit = std::min(exit, poly.b[i] / poly.A.row(i).dot(d));
    EXPECT_LE(exit, 0.5 + 1e-9) << "point " << p.transpose();
  }
  EXPECT_GE(poly.volume(), 4.0 / 3.0 * 0.125 - 1e-9);  // at least the octahedron itself
}

TEST(Regressions, EmptyHalfSpaceThatIsNotAxisAlignedIsNotASliver) {
  // No point with x + y + z > 0: the polytope must reach far into that half-space.
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : uniform_cloud(4000, 3, 10.0))
    if (p.sum() < -1.0) pts.push_back(p);
  const Polytope poly = generate(pts, Eigen::Vector3d::Zero());
  EXPECT_EQ(strictly_inside(poly, pts), 0u);
  const Eigen::Vector3d far = Eigen::Vector3d(5.0, 5.0, 5.0);
  EXPECT_TRUE(poly.contains(far)) << "volume " << poly.volume();
  EXPECT_GT(poly.query_depth, 0.1);
}

TEST(Regressions, AxisWithoutPointsReachesTheBox) {
  // Points only near the plane z = 0: along z the box bounds the polytope, not an artificial point.
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : uniform_cloud(2000, 4, 10.0))
    if (std::abs(p.z()) < 0.5 && p.head<2>().norm() > 3.0) pts.push_back(p);
  const Polytope poly = generate(pts, Eigen::Vector3d::Zero());
  EXPECT_EQ(strictly_inside(poly, pts), 0u);
  EXPECT_TRUE(poly.contains(Eigen::Vector3d(0.0, 0.0, 9.99)));
  EXPECT_TRUE(poly.contains(Eigen::Vector3d(0.0, 0.0, -9.99)));
}

TEST(Regressions, LargeCoordinatesUseAnAbsoluteTolerance) {
  // The same scene far from the origin gives the same polytope, translated, and nothing inside.
  const std::vector<Eigen::Vector3d> near = uniform_cloud(3600, 5, 10.0);
  const Eigen::Vector3d offset(4.0e5, -3.0e5, 1.0e3);
  std::vector<Eigen::Vector3d> far;
  for (const auto& p : near) far.push_back(p + offset);
  Options options;
  const Polytope a = generate(near, Eigen::Vector3d(0.1, 0.2, 0.3), options);
  options.box.min += offset;
  options.box.max += offset;
  const Polytope b = generate(far, Eigen::Vector3d(0.1, 0.2, 0.3) + offset, options);
  EXPECT_EQ(strictly_inside(b, far), 0u);
  EXPECT_NEAR(a.volume(), b.volume(), 1e-6 * a.volume());
}

TEST(Regressions, MarginKeepsTheQueryInside) {
  const std::vector<Eigen::Vector3d> pts = uniform_cloud(3600, 6, 10.0);
  Options options;
  options.margin = 0.2;
  Eigen::Vector3d query(0.0, 0.0, 0.0);
  double nearest = 1e9;
  for (const auto& p : pts) nearest = std::min(nearest, p.norm());
  ASSERT_GT(nearest, options.margin);
  const Polytope poly = generate(pts, query, options);
  EXPECT_GE((poly.b - poly.A * query).minCoeff(), options.margin - 1e-12);
  EXPECT_EQ(strictly_inside(poly, pts), 0u);
}

TEST(Regressions, QueryOutsideTheBoxIsAnError) {
  EXPECT_THROW(generate({}, Eigen::Vector3d(11.0, 0.0, 0.0)), std::invalid_argument);
  // Issue 12: "-90 m inside the box" for a query 90 m beyond it. Now: outside the box by 90 m.
  try {
    generate({}, Eigen::Vector3d(100.0, 0.0, 0.0));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the box by 90 m"), std::string::npos) << e.what();
  }
}

/// The message of generate's refusal of `options`, "" when it accepts them.
std::string refusal(const Options& options) {
  const std::vector<Eigen::Vector3d> points = {{3.0, 0.0, 0.0}, {0.0, -4.0, 1.0}};
  try {
    generate(points, Eigen::Vector3d::Zero(), options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Issue 12: radius_factor 1e200 crashed inside qhull, 100000 box samples ran out of memory, NaN margins
// were "negative". Every numeric option has a range, checked before any work, and the message names the
// option, its value and the range.
TEST(Regressions, OptionsOutsideTheirRangeAreRefusedNamingTheOption) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* name;
    void (*set)(Options&, double);
    double value;
    const char* expect;
  };
  const Case cases[] = {
      {"radius_factor", [](Options& o, double v) { o.radius_factor = v; }, 1e200,
       "outside its valid range (0.5, 1000]"},
      {"radius_factor", [](Options& o, double v) { o.radius_factor = v; }, 1e300, "outside"},
      {"radius_factor", [](Options& o, double v) { o.radius_factor = v; }, nan, "not a finite number"},
      {"radius_factor", [](Options& o, double v) { o.radius_factor = v; }, 0.5, "outside"},
      {"radius", [](Options& o, double v) { o.radius = v; }, inf, "not a finite number"},
      {"radius", [](Options& o, double v) { o.radius = v; }, -1.0, "outside"},
      {"margin", [](Options& o, double v) { o.margin = v; }, nan, "not a finite number"},
      {"margin", [](Options& o, double v) { o.margin = v; }, -0.1, "outside"},
      {"min_clearance", [](Options& o, double v) { o.min_clearance = v; }, 0.0, "outside"},
      {"hull_tolerance", [](Options& o, double v) { o.hull_tolerance = v; }, nan, "not a finite number"},
      {"hull_tolerance", [](Options& o, double v) { o.hull_tolerance = v; }, 1.0, "outside"},
      {"verify_tolerance", [](Options& o, double v) { o.verify_tolerance = v; }, -inf, "not a finite number"},
      {"box_face_samples", [](Options& o, double v) { o.box_face_samples = static_cast<int>(v); }, 100000,
       "[0, 64]"},
      {"box_face_samples", [](Options& o, double v) { o.box_face_samples = static_cast<int>(v); }, -1,
       "outside"},
      {"large_iterations", [](Options& o, double v) { o.large_iterations = static_cast<int>(v); }, 1e6,
       "outside"},
      {"star_cells", [](Options& o, double v) { o.star_cells = static_cast<int>(v); }, 257, "[0, 256]"},
      {"star_cells", [](Options& o, double v) { o.star_cells = static_cast<int>(v); }, -1, "outside"},
      {"box.max.z", [](Options& o, double v) { o.box.max.z() = v; }, nan, "not a finite number"},
      {"box.min.x", [](Options& o, double v) { o.box.min.x() = v; }, -1e300, "outside"},
  };
  for (const Case& c : cases) {
    Options options;
    c.set(options, c.value);
    const std::string why = refusal(options);
    EXPECT_NE(why.find(std::string(c.name) + " = "), std::string::npos)
        << c.name << " " << c.value << ": " << why;
    EXPECT_NE(why.find(c.expect), std::string::npos) << c.name << " " << c.value << ": " << why;
  }
  Options empty;
  empty.box.max.y() = empty.box.min.y();
  EXPECT_NE(refusal(empty).find("empty box: box.min.y"), std::string::npos) << refusal(empty);
  // The limits themselves are accepted and give a point-free polytope (no crash at the largest factor).
  Options edge;
  edge.radius_factor = limits::max_radius_factor;
  edge.box_face_samples = limits::max_box_face_samples;
  EXPECT_EQ(refusal(edge), "");
  const std::vector<Eigen::Vector3d> points = {{3.0, 0.0, 0.0}, {0.0, -4.0, 1.0}, {-2.0, 2.0, -2.0}};
  const Polytope p = generate(points, Eigen::Vector3d::Zero(), edge);
  for (const auto& x : points) EXPECT_FALSE(((p.A * x - p.b).array() < -1e-9).all()) << x.transpose();
  EXPECT_GT(p.volume(), 0.0);
}

std::vector<Eigen::Vector3d> read_xyz(const std::string& path) {
  std::ifstream in(path);
  std::vector<Eigen::Vector3d> pts;
  double x, y, z;
  while (in >> x >> y >> z) pts.emplace_back(x, y, z);
  return pts;
}

TEST(Scenes, BenchmarkScenesAreFreeAndReachTheReferenceVolumes) {
  const std::string dir = std::string(TOPOMAP_SHARED_DIR) + "/bench/polytope/";
  if (!std::ifstream(dir + "sphere.xyz")) GTEST_SKIP() << "no benchmark scenes in " << dir;
  // Volumes of the faithful re-implementation (paper mode) and of FIRI (large mode), from the README: the
  // larger of its two side-by-side runs (the room's FIRI figure was re-measured as 381.6 m^3).
  const std::vector<std::tuple<std::string, double, double>> scenes{
      {"sphere", 1907.0, 1940.4}, {"cuboid", 645.0, 735.0}, {"cross", 445.0, 486.5}, {"room", 140.0, 381.6}};
  for (const auto& [name, faithful, firi] : scenes) {
    const auto pts = read_xyz(dir + name + ".xyz");
    ASSERT_FALSE(pts.empty()) << name;
    Options options;
    if (name == "room") options.box.min.z() = -1.5, options.box.max.z() = 1.5;
    for (Mode mode : {Mode::paper, Mode::large}) {
      options.mode = mode;
      const Polytope poly = generate(pts, Eigen::Vector3d::Zero(), options);
      EXPECT_EQ(strictly_inside(poly, pts), 0u) << name;
      EXPECT_GE(poly.volume(), mode == Mode::paper ? faithful : firi) << name;
    }
  }
}

}  // namespace
}  // namespace topomap::polytope
