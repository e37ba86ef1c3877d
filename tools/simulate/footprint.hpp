#pragma once
/// \file
/// Footprints of objects on the x-y plane of the world frame, for keeping objects apart and off the road.

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace topomap::simulate {

/// A rectangle rotated by `yaw` about its centre, metres, world x-y.
struct Footprint {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  ///< along the yawed x and y axes
  double yaw = 0.0;

  Eigen::Vector2d axis_x() const { return {std::cos(yaw), std::sin(yaw)}; }
  Eigen::Vector2d axis_y() const { return {-std::sin(yaw), std::cos(yaw)}; }
  double bounding_radius() const { return half_size.norm(); }

  std::array<Eigen::Vector2d, 4> corners() const {
    const Eigen::Vector2d ex = half_size.x() * axis_x();
    const Eigen::Vector2d ey = half_size.y() * axis_y();
    return {center - ex - ey, center + ex - ey, center + ex + ey, center - ex + ey};
  }

  /// Distance from p to the rectangle (0 inside).
  double distance_to(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - center;
    const double dx = std::max(0.0, std::abs(d.dot(axis_x())) - half_size.x());
    const double dy = std::max(0.0, std::abs(d.dot(axis_y())) - half_size.y());
    return std::hypot(dx, dy);
  }

  /// True when the two rectangles, each grown by `gap / 2`, intersect (separating axis test).
  bool overlaps(const Footprint& other, double gap) const {
    if ((center - other.center).norm() > bounding_radius() + other.bounding_radius() + gap) return false;
    for (const Eigen::Vector2d& axis : {axis_x(), axis_y(), other.axis_x(), other.axis_y()}) {
      const double r1 =
          half_size.x() * std::abs(axis_x().dot(axis)) + half_size.y() * std::abs(axis_y().dot(axis));
      const double r2 = other.half_size.x() * std::abs(other.axis_x().dot(axis)) +
                        other.half_size.y() * std::abs(other.axis_y().dot(axis));
      if (std::abs((other.center - center).dot(axis)) > r1 + r2 + gap) return false;
    }
    return true;
  }
};

}  // namespace topomap::simulate
