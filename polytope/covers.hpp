#pragma once
/// \file
/// How many planes keep each point out: the turning's and the splitting's bookkeeping.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Whether plane p keeps x out: n.x >= offset - tolerance (metres); a dropped plane (offset +infinity) keeps
/// nothing out.
inline bool keeps_out(const Plane& p, const Eigen::Vector3d& x, double tolerance) {
  return p.offset < std::numeric_limits<double>::infinity() && p.signed_distance(x) >= -tolerance;
}

/// covers[k]: how many of `planes` keep out points_local[subset[k]]. False when a point is kept out by none
/// (inside: not a point-free polytope).
inline bool count_covers(const Planes& planes, const std::vector<Eigen::Vector3d>& points_local,
                         const std::vector<int>& subset, double tolerance,
                         std::vector<std::uint16_t>& covers) {
  covers.assign(subset.size(), 0);
  for (std::size_t k = 0; k < subset.size(); ++k) {
    const Eigen::Vector3d& x = points_local[static_cast<std::size_t>(subset[k])];
    for (const Plane& p : planes)
      covers[k] = static_cast<std::uint16_t>(covers[k] + keeps_out(p, x, tolerance));
    if (covers[k] == 0) return false;
  }
  return true;
}

/// After `removed` is replaced by the `count` planes at `added`: each point's count less `removed`, plus the
/// new planes that keep it out.
inline void recount_covers(const Plane& removed, const Plane* added, std::size_t count,
                           const std::vector<Eigen::Vector3d>& points_local, const std::vector<int>& subset,
                           double tolerance, std::vector<std::uint16_t>& covers) {
  for (std::size_t k = 0; k < subset.size(); ++k) {
    const Eigen::Vector3d& x = points_local[static_cast<std::size_t>(subset[k])];
    int c = covers[k] - (keeps_out(removed, x, tolerance) ? 1 : 0);
    for (std::size_t a = 0; a < count; ++a) c += keeps_out(added[a], x, tolerance) ? 1 : 0;
    covers[k] = static_cast<std::uint16_t>(c);
  }
}

}  // namespace topomap::polytope
