#pragma once
/// \file
/// Planar poses as Eigen::Isometry3d: z = 0, rotation about the z axis only.

#include <Eigen/Geometry>
#include <cmath>

namespace topomap::posegraph {

/// The angle in (-pi, pi] equal to `angle` modulo 2 pi (radians).
inline double wrap_angle(double angle) {
  return std::atan2(std::sin(angle), std::cos(angle));
}

/// The planar pose (x, y in metres, yaw in radians) as a 3D rigid transform.
inline Eigen::Isometry3d planar_pose(double x, double y, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, 0.0);
  return pose;
}

/// Rotation about z of a pose's x axis, in (-pi, pi] (radians).
inline double yaw_of(const Eigen::Isometry3d& pose) {
  return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
}

/// The planar pose nearest in the sense of keeping x, y and the heading of the x axis.
inline Eigen::Isometry3d project_to_plane(const Eigen::Isometry3d& pose) {
  return planar_pose(pose.translation().x(), pose.translation().y(), yaw_of(pose));
}

}  // namespace topomap::posegraph
