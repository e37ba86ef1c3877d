#pragma once
/// \file
/// Internal to the corridor: the leading path as a polyline parametrised by arc length, and the part of a
/// straight segment inside a polytope (exact, by clipping against each halfspace).

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace topomap::polytope::detail {

class Polyline {
 public:
  explicit Polyline(const std::vector<Eigen::Vector3d>& waypoints);
  double length() const { return arc_.back(); }
  std::size_t segments() const { return points_.size() - 1; }
  const Eigen::Vector3d& waypoint(std::size_t k) const { return points_[k]; }
  double arc_at_waypoint(std::size_t k) const { return arc_[k]; }
  /// The segment holding arc length s (the last one at the end), in [0, segments()).
  std::size_t segment_at(double s) const;
  Eigen::Vector3d point_at(double s) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> arc_;  ///< cumulative length at each waypoint, metres
};

/// Parameters [t_lo, t_hi] of {a + t (b - a) : t in [t_from, 1]} inside {x : A x <= b_vec + tolerance};
/// false when none.
bool clip_segment(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b, double tolerance,
                  const Eigen::Vector3d& a, const Eigen::Vector3d& b_end, double t_from, double& t_lo,
                  double& t_hi);

/// Arc length where the path, followed from s_from (inside the polytope), first leaves {A x <= b}; the
/// path's length when it never does.
double exit_arc(const Polyline& path, const Eigen::MatrixX3d& A, const Eigen::VectorXd& b, double s_from);

}  // namespace topomap::polytope::detail
