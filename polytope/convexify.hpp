#pragma once
/// \file
/// The paper's convexification of the star-convex polytope (its Alg. 1, in 3D).

#include <Eigen/Core>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Fraction of the tetrahedron (query, v0, v1, v2) on the query's side of {x : n.x <= offset} (offset > 0, so
/// the query is kept), from the heights h_k = n.v_k of its vertices (metres): dimensionless, in [0, 1].
double clipped_tetra_fraction(double h0, double h1, double h2, double offset);

/// Volume of the tetrahedron (query, a, b, c) on the query's side of {x : n.x <= offset} (query frame,
/// offset > 0, so the query is kept), cubic metres.
double clipped_tetra_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            const Eigen::Vector3d& n, double offset);

/// Hull H of the star vertices (query frame, query strictly inside); each facet's plane is pushed
/// towards the query to the star vertex, inside that facet's cone (apex: the query), lying furthest
/// behind it. Vertices on a cone boundary count for every cone they touch. Coplanar facets give
/// duplicate planes; the redundancy removal merges them. A face of H (its facets in one plane) with a box
/// virtual point among its vertices whose plane an input point binds is re-oriented (docs/algorithm.md,
/// step 5): its normal came from virtual points, the constraint from a measured one; a compass search over
/// normals keeps every input star vertex of the face's cone outside and maximises the volume kept of the
/// cones cut at their faces' planes (every facet of the face gets that plane, PlaneSource::Kind::fixed
/// through its binding input point). Faces, not facets, so that the result does not depend on how the hull
/// triangulates a face. Throws std::logic_error when the query is not strictly inside H (the box virtual
/// points make that impossible for valid input).
Planes convexify(const std::vector<Eigen::Vector3d>& star_local, const std::vector<PointRef>& star_refs,
                 double tolerance, ConvexHull3& hull);

}  // namespace topomap::polytope
