#pragma once
/// \file
/// Street-like scenes and a revisiting loop of keyframes, for the loop-closure and place-recognition
/// tests: the clouds are exact views of a scene, the estimates as drifted as a test asks.

#include <cmath>
#include <random>
#include <vector>

#include "mapping/model/topo_map.hpp"
#include "mapping/odometry/voxel_filter.hpp"

namespace topomap::mapping::testing {

constexpr double kPi = 3.14159265358979323846;

inline Eigen::Isometry3d pose(double x, double y, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  T.linear() = Eigen::AngleAxisd(yaw_deg * kPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

/// A street-like scene in the world frame (metres): ground at z = -1.7 within 25 m, and `boxes` upright
/// boxes (walls, cars) at random places, sampled on their vertical faces every 0.2 m.
inline std::vector<Eigen::Vector3d> street(unsigned seed, int boxes = 14) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> place(-20.0, 20.0), size(1.0, 6.0), height(1.0, 4.0);
  std::vector<Eigen::Vector3d> points;
  for (double x = -25; x <= 25; x += 0.5)
    for (double y = -25; y <= 25; y += 0.5)
      if (x * x + y * y < 625) points.emplace_back(x, y, -1.7);
  for (int b = 0; b < boxes; ++b) {
    const double cx = place(rng), cy = place(rng), sx = size(rng), sy = size(rng), h = height(rng);
    if (std::hypot(cx, cy) < 4.0) continue;  // keep the sensor's surroundings open
    for (double z = -1.7; z <= -1.7 + h; z += 0.2) {
      for (double t = -0.5; t <= 0.5; t += 0.2 / std::max(sx, sy)) {
        points.emplace_back(cx + t * sx, cy - 0.5 * sy, z);
        points.emplace_back(cx + t * sx, cy + 0.5 * sy, z);
        points.emplace_back(cx - 0.5 * sx, cy + t * sy, z);
        points.emplace_back(cx + 0.5 * sx, cy + t * sy, z);
      }
    }
  }
  return points;
}

/// `points_world` seen from a sensor at `T_world_sensor`, in the sensor frame, within 30 m.
inline std::vector<Eigen::Vector3d> seen_from(const std::vector<Eigen::Vector3d>& points_world,
                                              const Eigen::Isometry3d& T_world_sensor) {
  std::vector<Eigen::Vector3d> local;
  const Eigen::Isometry3d T_sensor_world = T_world_sensor.inverse();
  for (const auto& p : points_world) {
    const Eigen::Vector3d q = T_sensor_world * p;
    if (q.head<2>().norm() < 30.0) local.push_back(q);
  }
  return voxel_downsample(local, 0.2);
}

inline double rotation_error_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / kPi;
}

/// Keyframes 0..40 along a loop; keyframe 40 revisits keyframe 0's place. The estimates of keyframe 40
/// are off by `drift` (odometry drift), the clouds are the true views of `scene_0` and `scene_40`.
inline TopoMap revisit(const std::vector<Eigen::Vector3d>& scene_0,
                       const std::vector<Eigen::Vector3d>& scene_40, const Eigen::Isometry3d& T_world_40_true,
                       const Eigen::Isometry3d& drift) {
  TopoMap map;
  for (int k = 0; k <= 40; ++k) {
    Keyframe kf;
    kf.id = static_cast<KeyframeId>(k);
    const double a = 2.0 * kPi * k / 40.0;  // a circle of radius 20 m, 126 m driven
    kf.T_world_keyframe = kf.T_world_keyframe_odometry =
        pose(20.0 * std::sin(a), 20.0 * (1 - std::cos(a)), 0);
    map.keyframes.push_back(kf);
  }
  map.keyframes[0].T_world_keyframe = map.keyframes[0].T_world_keyframe_odometry =
      Eigen::Isometry3d::Identity();
  map.keyframes[0].points_local = seen_from(scene_0, Eigen::Isometry3d::Identity());
  map.keyframes[40].points_local = seen_from(scene_40, T_world_40_true);
  map.keyframes[40].T_world_keyframe = map.keyframes[40].T_world_keyframe_odometry = T_world_40_true * drift;
  return map;
}

}  // namespace topomap::mapping::testing
