#pragma once
/// \file
/// Scenes for the odometry tests, ray-cast by the simulator's lidar (tools/simulate): a street with
/// buildings, parked cars and poles, and a long featureless corridor.

#include <Eigen/Geometry>
#include <vector>

#include "tools/simulate/bvh.hpp"
#include "tools/simulate/lidar.hpp"
#include "tools/simulate/patches.hpp"
#include "tools/simulate/simulator.hpp"
#include "tools/simulate/trajectory.hpp"

namespace topomap::mapping::test {

/// The simulator's built-in loop trajectory (lidar poses, world frame), 300 frames.
inline const io::Poses& street_drive() {
  static const io::Poses drive = simulate::builtin_loop_trajectory(300);
  return drive;
}

/// The simulator's own street world (`topomap simulate`: ground heightfield, buildings, cars, poles,
/// trees) laid out along street_drive().
inline simulate::Bvh street_scene() {
  simulate::SimulationOptions options;
  options.lidar = "hdl64";  // the world reaches the longer range
  return simulate::world_mesh(simulate::simulated_world(street_drive(), options));
}

/// A corridor along x, 4 m wide and 3 m high (the sensor 1 m above its floor), 2 km long: smooth walls,
/// floor and ceiling and nothing else, so nothing fixes a translation along x.
inline simulate::Bvh corridor_scene() {
  using simulate::Patch;
  const Eigen::Vector3d along(2000, 0, 0), corner(-1000, -2, -1);
  std::vector<Patch> patches = {
      {corner, along, Eigen::Vector3d(0, 4, 0), true, simulate::SurfaceLabel::ground},
      {corner + Eigen::Vector3d(0, 0, 3), along, Eigen::Vector3d(0, 4, 0), true,
       simulate::SurfaceLabel::building},
      {corner, along, Eigen::Vector3d(0, 0, 3), true, simulate::SurfaceLabel::building},
      {corner + Eigen::Vector3d(0, 4, 0), along, Eigen::Vector3d(0, 0, 3), true,
       simulate::SurfaceLabel::building}};
  return simulate::Bvh(simulate::triangulate(patches));
}

/// One scan of `scene`, lidar frame, by the named model ("vlp16" or "hdl64"), from street_drive()[0] *
/// T_start_lidar (or T_start_lidar itself when not `from_drive_start`): the street's poses are relative
/// to the drive's start, where the world has its ground under the sensor.
inline std::vector<Eigen::Vector3d> scan_of(const simulate::Bvh& scene,
                                            const Eigen::Isometry3d& T_start_lidar,
                                            const char* lidar = "vlp16", std::uint64_t seed = 1,
                                            bool from_drive_start = true) {
  const simulate::LidarModel model = simulate::LidarModel::by_name(lidar);
  simulate::Rng rng(seed);
  return simulate::cast_scan(
             scene, model, model.ray_directions(),
             (from_drive_start ? street_drive()[0] : Eigen::Isometry3d::Identity()) * T_start_lidar, rng)
      .points;
}

inline Eigen::Isometry3d pose(double x, double y, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  T.linear() = Eigen::AngleAxisd(yaw_deg * 3.14159265358979323846 / 180.0, Eigen::Vector3d::UnitZ())
                   .toRotationMatrix();
  return T;
}

}  // namespace topomap::mapping::test
