#pragma once
/// \file
/// Verification of the point-free guarantee against every point, and repair of violations.

#include <Eigen/Core>
#include <limits>
#include <utility>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// max_i (n_i.p - offset_i) and its plane (-1 when there is none): >= -tolerance means p (query frame,
/// metres) is not strictly inside; minus it is how deep inside p is.
std::pair<double, int> outermost(const Planes& planes, const Eigen::Vector3d& p);

/// Indices of the first `count` points that are strictly inside: n_i.p < offset_i - tolerance for every
/// plane i (query frame, query strictly inside). With the polytope's `faces` (vertex indices per plane, from
/// the redundancy removal) the plane a point's direction leaves through is found by greedy ascent over
/// planes sharing a vertex, so many planes cost no full scan; `faces` may be null. A point farther than
/// `bounding_radius` (metres; the polytope lies in the ball of that radius about the query) is outside
/// without a test. Stops once `max_violators` are found (each costs a test against every plane).
void find_violators(const Planes& planes, const std::vector<std::vector<int>>* faces,
                    const std::vector<Eigen::Vector3d>& points_local, std::size_t count, double tolerance,
                    std::vector<int>& violators,
                    double bounding_radius = std::numeric_limits<double>::infinity(),
                    std::size_t max_violators = std::numeric_limits<std::size_t>::max());

/// Puts, for each violator not yet cut off, a plane through it: moves the nearest plane onto the point
/// (parallel, towards the query) when that keeps the query at least `margin` inside, else adds the plane
/// normal to the ray from the query. Shallowest violators first, so that one plane cuts off several.
/// Returns the number of planes moved or added.
int repair(Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
           const std::vector<PointRef>& refs, const std::vector<int>& violators, double margin,
           double tolerance);

}  // namespace topomap::polytope
