#pragma once
/// \file
/// Flat pieces of the world's surface. Both the ray-cast mesh (triangles) and the ground-truth surface
/// samples are made from the same patches, so the two agree exactly.

#include <Eigen/Geometry>
#include <vector>

#include "tools/simulate/world.hpp"

namespace topomap::simulate {

/// A parallelogram (corner, corner + e1, corner + e1 + e2, corner + e2) or a triangle (corner,
/// corner + e1, corner + e2), world frame, metres.
struct Patch {
  Eigen::Vector3d corner;
  Eigen::Vector3d e1;
  Eigen::Vector3d e2;
  bool parallelogram = true;
  SurfaceLabel label = SurfaceLabel::building;
};

/// One triangle of the ray-cast mesh, world frame.
struct Triangle {
  Eigen::Vector3d a;
  Eigen::Vector3d b;
  Eigen::Vector3d c;
  SurfaceLabel label = SurfaceLabel::building;
};

/// The obstacles' patches: box sides and tops (bottoms are buried in the ground), prism sides and pole caps,
/// icosphere faces of the crowns.
std::vector<Patch> obstacle_patches(const World& world);

/// The ground's patches: two triangles per present cell.
std::vector<Patch> ground_patches(const GroundHeightfield& ground);

/// Splits patches into triangles.
std::vector<Triangle> triangulate(const std::vector<Patch>& patches);

/// Unit-sphere vertices of the icosahedron subdivided once, three per face (80 faces).
std::vector<Eigen::Vector3d> icosphere_triangles();

}  // namespace topomap::simulate
