#pragma once
// A pose of the simulator's test trajectories: at (x, y, z), turned by `yaw` (radians) about world z.
#include <Eigen/Geometry>

namespace topomap::simulate {

inline Eigen::Isometry3d yaw_pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace topomap::simulate
