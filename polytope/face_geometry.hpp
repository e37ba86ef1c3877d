#pragma once
/// \file
/// Faces and volume of a polytope given by its non-redundant planes and its vertices.

#include <Eigen/Geometry>

#include "polytope/polytope.hpp"

namespace topomap::polytope {

/// Fills polytope.faces (vertices within `tolerance` of each plane, counter-clockwise seen from outside)
/// and polytope.volume_m3 (pyramids from `inside`, a point strictly inside), from A, b and vertices.
void compute_faces_and_volume(Polytope& polytope, const Eigen::Vector3d& inside, double tolerance);

}  // namespace topomap::polytope
