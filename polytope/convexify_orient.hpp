#pragma once
/// \file
/// Internal to convexify(): the faces of the hull H (its coplanar facets taken together) and the
/// re-orientation of the faces whose normal box virtual points gave but whose pushed plane an input point
/// binds (docs/algorithm.md, step 5).

#include <Eigen/Core>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/plane.hpp"

namespace topomap::polytope::detail {

/// Facets whose unit normals differ by at most this and whose offsets by at most this per metre of offset
/// lie in one plane (the rounding of a plane through coplanar points is about 1e-15; a cloud moved 1e6 m
/// away perturbs its points by 1.2e-10 m, which tilts a triangle with 1 m edges by about 1e-10).
constexpr double kCoplanar = 1e-8;

/// The faces of a hull: every facet in one plane, within kCoplanar, and connected across edges. A convex
/// polytope's face is one convex polygon, and the hull triangulates it one way or another by rounding (a box
/// face sampled on a grid, a cloud moved far away): a face, unlike a facet, does not depend on that.
struct HullFaces {
  std::vector<int> face_of;  ///< per facet, its face
  std::vector<int> start;    ///< face f's facets are facets[start[f], start[f + 1]), the lowest index first
  std::vector<int> facets;
  int count() const { return static_cast<int>(start.size()) - 1; }
};

/// Groups the hull's facets into faces by walking across edges from each facet to the neighbours in its
/// plane (compared with the face's first facet, so that a slightly curved surface is not chained into one).
void coplanar_faces(const ConvexHull3& hull, HullFaces& faces);

/// What the re-orientation works on: the hull's faces, the paper plane of each (its facets' planes pushed
/// as far as the nearest, so the polytope's plane parallel to the face), and per chosen face the input
/// star vertices that must stay outside (those in its cone, the closed union of its facets' cones).
struct OrientInput {
  const std::vector<Eigen::Vector3d>* star = nullptr;  ///< query frame, metres
  const ConvexHull3* hull = nullptr;
  const HullFaces* faces = nullptr;
  std::vector<double> face_offset;  ///< per face, its paper plane's distance from the query, metres
  std::vector<int> cone_start;      ///< the c-th chosen face's input star vertices are
  std::vector<int> cone_members;    ///<   cone_members[cone_start[c], cone_start[c + 1])
};

/// Re-orients the faces in `chosen`: per face a compass search over normals n with offset
/// min_w n.w over the face's input star vertices w (each stays outside, as the paper's push keeps them),
/// maximising the volume kept of a stand-in for the polytope (every face's cone cut at its paper plane, the
/// chosen face's own cone uncut). Every facet of a re-oriented face gets its plane, a
/// PlaneSource::Kind::fixed one through its binding vertex (star_refs).
void orient_faces(const OrientInput& in, const std::vector<PointRef>& star_refs,
                  const std::vector<int>& chosen, Planes& planes);

}  // namespace topomap::polytope::detail
