#pragma once
/// \file
/// The analytic description of a simulated outdoor world: ground heightfields (one per pass of the
/// trajectory, ground_passes.hpp) and simple obstacles.
/// Frame: `world` = the lidar frame of the first simulated pose (x forward, y left, z up), metres.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "tools/simulate/ground.hpp"

namespace topomap::simulate {

/// What a surface is; stored with every triangle and every surface sample.
enum class SurfaceLabel : std::uint8_t { ground = 0, building = 1, pole = 2, trunk = 3, crown = 4, car = 5 };

/// Lower-case name of a label ("ground", "building", ...), as used in world.json.
std::string label_name(SurfaceLabel label);

/// A box standing on the ground, rotated by `yaw` about z (building or parked car).
struct BoxObject {
  SurfaceLabel label = SurfaceLabel::building;
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();  ///< footprint centre, world x, y
  Eigen::Vector3d size = Eigen::Vector3d::Ones();       ///< extent along the yawed x, y and along z
  double yaw = 0.0;                                     ///< radians, about world z
  double base_z = 0.0;                                  ///< bottom face (below the ground, so no gap shows)
};

/// A vertical cylinder (street light, sign post), meshed as a prism with `kPoleSides` sides and a top cap.
struct PoleObject {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();
  double radius = 0.15;
  double height = 6.0;  ///< above base_z
  double base_z = 0.0;
};

/// A tree: a cylindrical trunk (prism with `kTrunkSides` sides) carrying a spherical crown
/// (an icosphere: the icosahedron subdivided once, vertices on the sphere).
struct TreeObject {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();
  double trunk_radius = 0.2;
  double trunk_height = 2.5;  ///< from base_z to the crown centre
  double crown_radius = 2.0;
  double base_z = 0.0;
  double crown_center_z() const { return base_z + trunk_height; }
};

constexpr int kPoleSides = 12;
constexpr int kTrunkSides = 8;

/// Everything that rays can hit. The scan of pose i sees every obstacle and grounds[ground_of_pose[i]].
struct World {
  std::vector<GroundHeightfield> grounds;     ///< one per pass of the trajectory, in the order driven
  std::vector<double> ground_begin_along;     ///< where each pass begins along the path, metres
  std::vector<std::uint32_t> ground_of_pose;  ///< the pass of each pose the world was laid out for
  std::vector<BoxObject> boxes;
  std::vector<PoleObject> poles;
  std::vector<TreeObject> trees;
};

}  // namespace topomap::simulate
