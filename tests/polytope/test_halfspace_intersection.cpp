// The shared halfspace intersection (polytope/halfspace_intersection.hpp): its check, and its exact fallback
// on nearly flat polytopes far from the origin, against CGAL's exact halfspace_intersection_3 called here.
#include <gtest/gtest.h>

#include <CGAL/Convex_hull_3/dual/halfspace_intersection_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "polytope/convex_hull.hpp"
#include "polytope/halfspace_intersection.hpp"
#include "polytope/halfspace_intersection_internal.hpp"

namespace topomap::polytope {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

struct Exact {
  std::set<int> face_planes;  ///< input planes with a face of at least three distinct vertices
  double volume = 0.0;
};

/// CGAL's exact intersection; a facet's plane is the first input plane holding all its vertices.
Exact exact_intersection(const Planes& planes, const Eigen::Vector3d& inside) {
  std::vector<K::Plane_3> cgal;
  for (const Plane& p : planes) cgal.emplace_back(p.n.x(), p.n.y(), p.n.z(), -p.offset);
  CGAL::Polyhedron_3<K> poly;
  const K::Point_3 origin(inside.x(), inside.y(), inside.z());
  CGAL::halfspace_intersection_3(cgal.begin(), cgal.end(), poly, boost::make_optional(origin));
  Exact result;
  K::FT volume = 0;
  for (auto f = poly.facets_begin(); f != poly.facets_end(); ++f) {
    std::vector<K::Point_3> loop;
    auto h = f->facet_begin();
    do {
      if (loop.empty() || (loop.back() != h->vertex()->point() && loop.front() != h->vertex()->point()))
        loop.push_back(h->vertex()->point());
    } while (++h != f->facet_begin());
    if (loop.size() < 3) continue;
    for (std::size_t k = 1; k + 1 < loop.size(); ++k)
      volume += CGAL::volume(origin, loop[0], loop[k], loop[k + 1]);
    for (std::size_t i = 0; i < cgal.size(); ++i)
      if (std::all_of(loop.begin(), loop.end(), [&](const K::Point_3& v) { return cgal[i].has_on(v); })) {
        result.face_planes.insert(static_cast<int>(i));
        break;
      }
  }
  result.volume = std::abs(CGAL::to_double(volume));
  return result;
}

Plane plane(const Eigen::Vector3d& n, double offset) {
  Plane p;
  p.n = n.normalized();
  p.offset = offset;
  return p;
}

/// The faces x = +-1, then y = +-1, ... of the first `axes` coordinate axes (a unit cube for 3).
Planes unit_planes(int axes) {
  Planes planes;
  for (int axis = 0; axis < axes; ++axis)
    for (double s : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = s;
      planes.push_back(plane(n, 1.0));
    }
  return planes;
}

/// A slab `thickness` metres thin around z = centre.z, two metres wide, plus `tilted` planes nearly parallel
/// to its top (normals within `tilt` radians of +z) that each cut a sliver off it. World coordinates.
Planes thin_slab(const Eigen::Vector3d& centre, double thickness, int tilted, double tilt,
                 std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Planes planes;
  for (int axis = 0; axis < 2; ++axis)
    for (double s : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = s;
      planes.push_back(plane(n, s * centre[axis] + 1.0));
    }
  planes.push_back(plane(-Eigen::Vector3d::UnitZ(), -(centre.z() - 0.5 * thickness)));
  planes.push_back(plane(Eigen::Vector3d::UnitZ(), centre.z() + 0.5 * thickness));
  for (int k = 0; k < tilted; ++k) {
    // Through a point just below the top towards the rim, tilted down away from the centre: it cuts a
    // sliver off that side and leaves the middle of the slab.
    const Eigen::Vector2d rim(u(rng), u(rng));
    const Eigen::Vector3d away = Eigen::Vector3d(rim.x(), rim.y(), 0.0).normalized();
    const Eigen::Vector3d n = (Eigen::Vector3d::UnitZ() + tilt * away).normalized();
    const Eigen::Vector3d at = centre + 0.5 * (1.0 + std::abs(u(rng))) * away +
                               Eigen::Vector3d(0.0, 0.0, 0.5 * thickness * (0.3 + 0.6 * std::abs(u(rng))));
    planes.push_back(plane(n, n.dot(at)));
  }
  return planes;
}

TEST(HalfspaceIntersection, BoxHasEightVerticesSixOrderedFacesAndItsVolume) {
  Planes planes;
  for (int axis = 0; axis < 3; ++axis)
    for (double s : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = s;
      planes.push_back(plane(n, 1.0 + axis));  // half-widths 1, 2, 3 m
    }
  planes.push_back(planes[1]);                                    // a duplicate: one face
  planes.push_back(plane(Eigen::Vector3d(1.0, 1.0, 1.0), 10.0));  // beyond every vertex: no face
  planes.push_back(plane(Eigen::Vector3d(1.0, 1.0, 0.0), std::sqrt(2.0) * 1.5));  // touches an edge only
  HalfspaceIntersection out;
  ASSERT_TRUE(intersect_halfspaces(planes, Eigen::Vector3d(0.1, 0.2, 0.3), out)) << out.problem;
  EXPECT_EQ(out.vertices.size(), 8u);
  EXPECT_EQ(std::set<int>(out.face_plane.begin(), out.face_plane.end()), (std::set<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_NEAR(out.volume_m3, 2.0 * 4.0 * 6.0, 1e-12);
  EXPECT_FALSE(out.exact);
  EXPECT_EQ(check_intersection(planes, Eigen::Vector3d::Zero(), out), "");
  for (std::size_t f = 0; f < out.faces.size(); ++f) {  // counter-clockwise seen from outside
    const auto& face = out.faces[f];
    ASSERT_EQ(face.size(), 4u);
    const Eigen::Vector3d a = out.vertices[face[0]], b = out.vertices[face[1]], c = out.vertices[face[2]];
    EXPECT_GT((b - a).cross(c - b).dot(planes[out.face_plane[f]].n), 0.0) << "face " << f;
  }
}

TEST(HalfspaceIntersection, UnboundedAndEmptyAreRefusedWithAReason) {
  Planes planes = unit_planes(2);
  HalfspaceIntersection out;
  EXPECT_FALSE(intersect_halfspaces(planes, Eigen::Vector3d::Zero(), out));  // a prism open along z
  EXPECT_NE(out.problem, "");
  planes.push_back(plane(Eigen::Vector3d::UnitZ(), 1.0));
  planes.push_back(plane(-Eigen::Vector3d::UnitZ(), 1.0));
  EXPECT_FALSE(intersect_halfspaces(planes, Eigen::Vector3d(2.0, 0.0, 0.0), out));  // not inside
  EXPECT_NE(out.problem.find("not strictly inside"), std::string::npos) << out.problem;
}

TEST(HalfspaceIntersection, CheckFindsAVertexOutsideAndABrokenSurface) {
  Planes planes = unit_planes(3);
  HalfspaceIntersection out;
  ASSERT_TRUE(intersect_halfspaces(planes, Eigen::Vector3d::Zero(), out));
  HalfspaceIntersection moved = out;
  moved.vertices[0] *= 1.0 + 1e-6;
  EXPECT_NE(check_intersection(planes, Eigen::Vector3d::Zero(), moved), "");
  HalfspaceIntersection open = out;
  open.faces.pop_back();
  open.face_plane.pop_back();
  EXPECT_NE(check_intersection(planes, Eigen::Vector3d::Zero(), open), "");
  HalfspaceIntersection flat = out;
  flat.volume_m3 = 0.0;
  EXPECT_NE(check_intersection(planes, Eigen::Vector3d::Zero(), flat), "");
}

// Nearly flat polytopes far from the origin: 1e-7 m thin slabs at 1e5 m with nearly parallel planes cutting
// slivers off them. Whatever path computed each (floating point, or the exact fallback when the check
// failed), the result is CGAL's: the same face planes and volume, and it passes the check.
TEST(HalfspaceIntersection, AVertexTheAscentCannotReachIsStillFound) {
  // The planes of a generate() case (soak seed 81866 of GenerateStress: a nearly flat cloud moved 1e6 m
  // away; query frame, kind as PlaneSource::Kind) as its redundancy removal met them. The floating-point
  // result passed the local tests, and the steepest ascent of four face planes never reached a vertex 0.3 m
  // outside them, so the wrong mesh was returned. Every vertex must be inside every plane.
  const double rows[][5] = {
      {0.0096043623847508197, -0.038168499252223528, -0.9992251607560807, 0.9788623744768945, 1},
      {-0.94038960401605132, -0.30098680022696822, -0.15834878827343588, 3.2963854933608512, 1},
      {-0.30328360198904847, 0.93142081286630241, 0.2011823206050295, 0.76497967332061689, 1},
      {0.68104203717675482, -0.73224431960796776, 0, 6.196863282387568, 1},
      {-0.94038960372559988, -0.30098680020612123, -0.15834879003797195, 3.2963854920072637, 1},
      {-0.80665407928072042, -0.59102385432381077, 0, 3.5152021949275882, 1},
      {0.12030560046689573, -0.5784870089529216, 0.80677093587275583, 2.199762531254029, 4},
      {0.019695609218988167, -0.99980602267514518, 0, 3.9700919609506564, 1},
      {-0.94038960403504424, -0.30098680027297542, -0.15834878807319269, 3.2963854934866395, 1},
      {-0.28033452960065464, 0.95990236561515974, 0, 0.68559909096474669, 1},
      {-0.12510851959182109, 0.15882456120209265, -0.97934805717094564, 1.0490692745277448, 1},
      {-0.83192427350561582, -0.53493055882115303, -0.14748322071151793, 3.4509384951789475, 1},
      {-0.94038960461426657, -0.30098679832189512, -0.15834878834193389, 3.2963854913354327, 1},
      {-0.94038960400298455, -0.30098680022007235, -0.15834878836414354, 3.2963854933033168, 1},
      {-0.34923189750641342, 0.8035862950083078, -0.48196073308817483, 1.1426315023395586, 1},
      {-0.064108674097250531, 0.035511976152911816, -0.99731087302566168, 0.94041869164486735, 1},
      {-0.94038960400878224, -0.30098680023511942, -0.1583487883011114, 3.2963854933293679, 1},
      {-0.02805345861929506, -0, -0.99960642427882351, 0.88031364382733412, 1},
      {-0.94038960400970384, -0.30098680026366464, -0.15834878824138027, 3.296385493335745, 1},
      {-0.22292416336342491, -0.1101767340294961, -0.96858964720221474, 1.5730643948328775, 1},
      {-0.94038960398860671, -0.3009868002518038, -0.15834878838921512, 3.2963854933908596, 1},
      {-0.36027505201203014, 0.90196376099792486, -0.23804046030918247, 0.98260588458302689, 1},
      {-0.94038960368071844, -0.30098679994133776, -0.15834879080780662, 3.2963854940685007, 1},
      {-0.83066140944302291, -0.54278085040181778, -0.12405874132526952, 3.4608382508264754, 1},
      {-0.940389604168414, -0.30098679968531922, -0.15834878839815386, 3.2963854937962527, 1},
      {-0.94038960359280332, -0.30098680193890326, -0.15834878753296971, 3.2963854922558249, 1},
      {-0.362466224218496, 0.88054389610623196, -0.3053861217063476, 1.0359770218792617, 1},
      {-0.94038960177715447, -0.30098680747313983, -0.15834878779621861, 3.2963855012170273, 1},
      {-0.94038960406275851, -0.30098680004462169, -0.15834878834265548, 3.2963854931731538, 1},
      {-0.9403896040268469, -0.30098680018247009, -0.15834878829390617, 3.2963854933110279, 1},
      {-0.81414253871322462, -0.5041868414173214, -0.28804089223443652, 3.4207582768886446, 1},
      {-0.94038960116897496, -0.30098680966599628, -0.15834878723988297, 3.296385503894391, 1},
      {-0.83133737438531807, -0.54017352756806791, -0.1307315190181578, 3.4569857871417109, 1},
      {-0.94038960540025129, -0.30098680069704964, -0.1583487791595326, 3.2963855004750977, 1},
      {-0.075813253389501747, -0.037210625182694315, 0.99642747853720504, 0.52985909595399605, 1},
      {-0.053089757992332148, -0.021566032442048501, 0.99835684193630092, 0.43538119887376614, 1},
      {-0.015654356166714033, 0, 0.99987746305885183, 0.29610661996318888, 1},
      {-0.015654356166714033, 0, 0.99987746305885172, 0.29610661996318888, 1},
      {-0.0258448189188368, 0.018967937702705755, 0.99948599923878811, 0.31618752426794489, 1},
      {-1, 0, 0, 9.9645906747318804, 0},
      {1, 0, 0, 7.1090797134675086, 0},
      {0, -1, 0, 3.9989881879882887, 0},
      {0, 1, 0, 0.29726974340155721, 0},
      {0, 0, -1, 0.84059100074227899, 0},
      {0, 0, 1, 0.2737895764876157, 0}};
  Planes planes;
  for (const auto& r : rows) {
    Plane p;
    p.n = Eigen::Vector3d(r[0], r[1], r[2]);
    p.offset = r[3];
    p.source.kind = static_cast<PlaneSource::Kind>(static_cast<int>(r[4]));
    planes.push_back(p);
  }
  for (const CheckScope scope : {CheckScope::kKeptAndBoxPlanes, CheckScope::kEveryPlane}) {
    ConvexHull3 hull;
    HalfspaceIntersection result;
    ASSERT_TRUE(intersect_halfspaces(planes, Eigen::Vector3d::Zero(), hull, result, scope)) << result.problem;
    for (std::size_t f = 0; f < result.face_plane.size(); ++f) {
      const Plane& p = planes[static_cast<std::size_t>(result.face_plane[f])];
      for (const Eigen::Vector3d& v : result.vertices)
        EXPECT_LT(p.n.dot(v) - p.offset, 1e-6) << "face plane " << result.face_plane[f];
    }
  }
}

TEST(HalfspaceIntersection, ThinSlabsFarFromTheOriginAgreeWithCgalAndDriveTheExactFallback) {
  std::mt19937 rng(11);
  const std::size_t fallbacks_before = exact_fallback_count();
  int cases = 0, exact_cases = 0;
  for (double offset : {0.0, 1e5}) {
    for (double thickness : {1e-7, 1e-5}) {
      for (double tilt : {1e-3, 1e-6, 1e-9}) {
        for (int trial = 0; trial < 6; ++trial) {
          const Eigen::Vector3d centre(offset, -0.5 * offset, 0.25 * offset);
          const Planes planes = thin_slab(centre, thickness, 4 + 4 * trial, tilt, rng);
          const std::string what = "offset " + std::to_string(offset) + " m, thickness " +
                                   std::to_string(thickness) + " m, tilt " + std::to_string(tilt) +
                                   ", trial " + std::to_string(trial);
          const Eigen::Vector3d inside = centre - Eigen::Vector3d(0.0, 0.0, 0.25 * thickness);
          HalfspaceIntersection out;
          ASSERT_TRUE(intersect_halfspaces(planes, inside, out)) << what << ": " << out.problem;
          const Exact exact = exact_intersection(planes, inside);
          EXPECT_EQ(check_intersection(planes, inside, out), "") << what;
          if (out.exact) {  // the fallback: CGAL's answer, rounded
            EXPECT_EQ(std::set<int>(out.face_plane.begin(), out.face_plane.end()), exact.face_planes) << what;
            EXPECT_NEAR(out.volume_m3, exact.volume, 1e-12 * exact.volume) << what;
          } else {  // passed the check: no vertex beyond the exact polytope by more than its tolerance
            double reach = 0.0, min_depth = 1e300, area = 0.0;
            for (const Eigen::Vector3d& v : out.vertices) reach = std::max(reach, (v - inside).norm());
            for (const Plane& p : planes) min_depth = std::min(min_depth, p.offset - p.n.dot(inside));
            for (const auto& face : out.faces)
              for (std::size_t k = 1; k + 1 < face.size(); ++k)
                area += 0.5 * (out.vertices[face[k]] - out.vertices[face[0]])
                                  .cross(out.vertices[face[k + 1]] - out.vertices[face[0]])
                                  .norm();
            const double tolerance = check_tolerance_m(reach, min_depth);
            EXPECT_NEAR(out.volume_m3, exact.volume, tolerance * area + 1e-9 * exact.volume) << what;
            EXPECT_LE(tolerance, 1.01e-3 * 0.25 * thickness) << what;
          }
          exact_cases += out.exact ? 1 : 0;
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(exact_fallback_count() - fallbacks_before, static_cast<std::size_t>(exact_cases));
  EXPECT_GT(exact_cases, 0) << "no case of " << cases << " needed the exact fallback";
  EXPECT_LT(exact_cases, cases) << "floating point should do most of them";
  std::cout << exact_cases << " of " << cases << " cases took the exact fallback\n";
}

// CGAL orders its facets and vertices by memory address, which changes from run to run (a map built twice
// differed by the order of one polytope's vertices). The fallback's output is in a canonical order
// instead: faces by plane, each from its lowest vertex; the same bits whatever the heap looked like.
TEST(HalfspaceIntersection, TheExactFallbackIsCanonicalWhateverTheHeap) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::Vector3d centre(1e5, -5e4, 2.5e4);
    const Planes planes = thin_slab(centre, 1e-7, 8 + 4 * trial, 1e-6, rng);
    const Eigen::Vector3d inside = centre - Eigen::Vector3d(0.0, 0.0, 0.25e-7);
    HalfspaceIntersection first, second;
    ASSERT_TRUE(exact_halfspace_intersection(planes, inside, first)) << first.problem;
    std::vector<std::vector<double>> clutter;  // moves later allocations elsewhere
    for (int k = 0; k < 200; ++k) clutter.emplace_back(static_cast<std::size_t>(1 + (k * 37) % 97));
    ASSERT_TRUE(exact_halfspace_intersection(planes, inside, second)) << second.problem;
    EXPECT_TRUE(std::is_sorted(first.face_plane.begin(), first.face_plane.end()));
    for (const auto& face : first.faces) EXPECT_EQ(face.front(), *std::min_element(face.begin(), face.end()));
    EXPECT_EQ(first.faces, second.faces);
    EXPECT_EQ(first.face_plane, second.face_plane);
    ASSERT_EQ(first.vertices.size(), second.vertices.size());
    for (std::size_t v = 0; v < first.vertices.size(); ++v) EXPECT_EQ(first.vertices[v], second.vertices[v]);
    EXPECT_EQ(first.volume_m3, second.volume_m3);
  }
}

}  // namespace
}  // namespace topomap::polytope
