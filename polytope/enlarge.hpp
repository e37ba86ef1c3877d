#pragma once
/// \file
/// Large mode: enlarging a point-free polytope with separating planes around an inscribed ellipsoid.

#include <Eigen/Core>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Ellipsoid {centre + L u : |u| <= 1}, query frame, metres.
struct Ellipsoid {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d L = Eigen::Matrix3d::Identity();
};

/// An ellipsoid inside the polytope: the uniform solid's inertia ellipsoid (centroid, L L^T = 5 covariance),
/// shrunk until it touches the nearest plane. `vertices` and `faces` describe the polytope of `planes`.
Ellipsoid inertia_ellipsoid(const Planes& planes, const std::vector<Eigen::Vector3d>& vertices,
                            const std::vector<std::vector<int>>& faces);

/// Separating planes around the ellipsoid: repeatedly the obstacle nearest in the ellipsoid's metric gives
/// the plane tangent to the grown ellipsoid through it, and every obstacle that plane cuts off is done
/// (the separating step of IRIS and FIRI). A plane that would leave the query less than `margin` inside is
/// replaced by the plane through the obstacle normal to the ray from the query. Returns `planes` (obstacles
/// they cut off need no plane of their own) with the new planes after them. An obstacle counts as cut off
/// within `cut_tolerance` metres inside a plane (the splitting's 1e-7 m: the same decision 1e6 m away).
Planes separating_planes(const Ellipsoid& ellipsoid, const std::vector<Eigen::Vector3d>& points_local,
                         const std::vector<PointRef>& refs, const std::vector<int>& obstacles, double margin,
                         Planes planes = {}, double cut_tolerance = 0.0);

}  // namespace topomap::polytope
