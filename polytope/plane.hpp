#pragma once
/// \file
/// A halfspace during construction, in the query frame (input frame translated so the query is the origin).

#include <Eigen/Core>
#include <Eigen/Geometry>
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

}  // namespace topomap::polytope
