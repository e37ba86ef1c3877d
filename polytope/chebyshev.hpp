#pragma once
/// \file
/// Chebyshev centre of a bounded polytope (centre of its largest inscribed ball) by a small linear program.

#include <Eigen/Core>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

struct ChebyshevBall {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< same frame as the planes
  double radius = 0.0;                               ///< metres; <= 0 when the polytope has no interior
  bool solved = false;  ///< false: unbounded or iteration limit (should not happen)
};

/// max r s.t. n_i.c + r <= offset_i: the deepest point LP (polytope/deepest_point.hpp). The polytope must
/// be bounded.
ChebyshevBall chebyshev_ball(const Planes& planes);

}  // namespace topomap::polytope
