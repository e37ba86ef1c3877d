#pragma once
/// \file
/// Faces and volume of a polytope given by its non-redundant planes and its vertices.

#include <Eigen/Geometry>

#include "polytope/polytope.hpp"

namespace topomap::polytope {

/// Orders each face of polytope.faces (one list of vertex indices per row of A, as found by the redundancy
/// removal) counter-clockwise seen from outside, and sets polytope.volume_m3 (pyramids from `inside`, a point
/// strictly inside).
void order_faces_and_volume(Polytope& polytope, const Eigen::Vector3d& inside);

}  // namespace topomap::polytope
