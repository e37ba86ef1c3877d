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

/// Sets polytope.volume_m3 from faces already ordered counter-clockwise seen from outside (as the
/// halfspace intersection gives them), without reordering: pyramids from `inside`, strictly inside.
void volume_of_ordered_faces(Polytope& polytope, const Eigen::Vector3d& inside);

/// The area (square metres) of a face loop ordered counter-clockwise seen from the side its plane's unit
/// normal `n` points to (negative for the other order); `centre` is any point, nearby for accuracy.
double loop_area_m2(const Eigen::Vector3d& n, const Eigen::Vector3d& centre,
                    const std::vector<Eigen::Vector3d>& vertices, const std::vector<int>& face);

/// Orders the vertices of one face (indices into `vertices`, all on the plane of unit normal `n`)
/// counter-clockwise seen from the side `n` points to, and returns the face's area (square metres).
/// Faces of fewer than three vertices are left as they are (area 0).
double order_face_loop(const Eigen::Vector3d& n, const std::vector<Eigen::Vector3d>& vertices,
                       std::vector<int>& face);

}  // namespace topomap::polytope
