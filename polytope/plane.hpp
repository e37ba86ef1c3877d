#pragma once
/// \file
/// A halfspace during construction, in the query frame (input frame translated so the query is the origin).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "polytope/polytope.hpp"

namespace topomap::polytope {

/// {x : n.x <= offset}, n a unit vector, query frame, metres; with how to rebuild it from points.
struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitX();
  double offset = 0.0;
  PlaneSource source;

  double signed_distance(const Eigen::Vector3d& x) const { return n.dot(x) - offset; }
};

using Planes = std::vector<Plane>;

/// Removes the planes whose offset is +infinity (dropped: they keep nothing out), keeping the others' order.
inline void erase_dropped(Planes& planes) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < planes.size(); ++i)
    if (planes[i].offset < std::numeric_limits<double>::infinity()) planes[kept++] = planes[i];
  planes.resize(kept);
}

}  // namespace topomap::polytope
