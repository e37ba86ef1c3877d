#pragma once
/// \file
/// Turning the relaxed planes to face the points they alone keep out.

#include <Eigen/Core>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// The point of the convex hull of `points` nearest the origin (Wolfe's algorithm: a sequence of affine
/// minimisations over at most four of the points, each a corral of the next). Metres, any frame whose
/// origin is the reference; the origin must not be in the hull (the result is then not defined).
Eigen::Vector3d nearest_point_of_hull(const std::vector<Eigen::Vector3d>& points);

/// Turns each plane of a point-free polytope, nearest first, to the farthest plane from the query (the
/// origin) that keeps out the points it alone keeps out: the plane through the point of their convex hull
/// nearest the query, normal to the ray to it. The relaxation (relax.hpp) moves a plane parallel only; a
/// plane the convexification tilted across two surfaces (through a pillar's foot and the floor) stays tilted,
/// although the points it alone keeps out, once the floor plane keeps the floor's out, may lie on one
/// surface. A turn is made when it moves the plane's nearest point away from the query by more than
/// `tolerance` and grows the polytope (bounded by the planes given, among them the six box faces, which stay)
/// by more than a 1e-9 fraction of its volume: a turned plane cuts part of the polytope as it gains
/// elsewhere. A plane no point needs is dropped. The points (query frame, metres) are points_local at
/// `subset`, and stay outside at least one plane throughout ("outside": n.p >= offset - tolerance). A turned
/// plane has PlaneSource::Kind::fixed through its binding point (from `refs`); a turn to an offset below
/// `min_offset` (the margin) is not made. Returns the number of planes turned or dropped; 0 when a point of
/// the set is inside or a box face is missing. The result is not reduced and must be verified as any other
/// (docs/algorithm.md, step 7c "Turning").
int turn_planes(Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
                const std::vector<PointRef>& refs, const std::vector<int>& subset, double tolerance,
                double min_offset);

}  // namespace topomap::polytope
