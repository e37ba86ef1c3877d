#pragma once
/// \file
/// The paper's convexification of the star-convex polytope (its Alg. 1, in 3D).

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Fraction of the tetrahedron (query, v0, v1, v2) on the query's side of {x : n.x <= offset} (offset > 0, so
/// the query is kept), from the heights h_k = n.v_k of its vertices (metres): dimensionless, in [0, 1].
inline double clipped_tetra_fraction(double h0, double h1, double h2, double offset) {
  // With s_k = h_k - offset (> 0 beyond the plane) and the apex at -offset. In each case the formula is a
  // sum of products of non-negative terms over such products: no cancellation, whatever the shape.
  const double s[3] = {h0 - offset, h1 - offset, h2 - offset};
  int beyond[3], inside[3], n_beyond = 0, n_inside = 0;
  for (int k = 0; k < 3; ++k) {
    if (s[k] > 0.0)
      beyond[n_beyond++] = k;
    else
      inside[n_inside++] = k;
  }
  if (n_beyond == 0) return 1.0;
  if (n_beyond == 3)  // the corner at the apex is kept, scaled along each edge
    return (offset / h0) * (offset / h1) * (offset / h2);
  if (n_beyond == 1) {  // the corner at the vertex beyond is cut off, scaled along its three edges
    const double x = s[beyond[0]];
    const double cut = (x / (x + offset)) * (x / (x - s[inside[0]])) * (x / (x - s[inside[1]]));
    return std::max(0.0, 1.0 - cut);
  }
  // Two beyond (x, y), the apex and z kept. The volume fraction of a tetrahedron where a linear function is
  // below a level is sum_i (level - f_i)_+^3 / prod_{j != i} (f_j - f_i) over its vertices; for two values
  // below (a1 = offset at the apex, a2 = -s_z) and two above (b1 = s_x, b2 = s_y) it factors to this.
  const double a1 = offset, a2 = -s[inside[0]], b1 = s[beyond[0]], b2 = s[beyond[1]];
  const double kept =
      a1 * a1 * a2 * a2 + a1 * a2 * (a1 + a2) * (b1 + b2) + (a1 * a1 + a1 * a2 + a2 * a2) * b1 * b2;
  return kept / ((a1 + b1) * (a1 + b2) * (a2 + b1) * (a2 + b2));
}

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
