#include "polytope/corridor_path.hpp"

#include <algorithm>
#include <limits>

namespace topomap::polytope::detail {

Polyline::Polyline(const std::vector<Eigen::Vector3d>& waypoints) : points_(waypoints) {
  arc_.push_back(0.0);
  for (std::size_t k = 1; k < points_.size(); ++k)
    arc_.push_back(arc_.back() + (points_[k] - points_[k - 1]).norm());
}

std::size_t Polyline::segment_at(double s) const {
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - arc_.begin() - 1, 0));
  return std::min(k, segments() - 1);
}

Eigen::Vector3d Polyline::point_at(double s) const {
  const std::size_t k = segment_at(s);
  const double len = arc_[k + 1] - arc_[k];
  if (!(len > 0.0)) return points_[k];
  const double t = std::clamp((s - arc_[k]) / len, 0.0, 1.0);
  return points_[k] + t * (points_[k + 1] - points_[k]);
}

bool clip_segment(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b, double tolerance,
                  const Eigen::Vector3d& a, const Eigen::Vector3d& b_end, double t_from, double& t_lo,
                  double& t_hi) {
  t_lo = t_from;
  t_hi = 1.0;
  const Eigen::Vector3d d = b_end - a;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    const double slope = A.row(i).dot(d);
    const double slack = b[i] + tolerance - A.row(i).dot(a);  // a + t d inside when t * slope <= slack
    if (slope > 0.0) {
      t_hi = std::min(t_hi, slack / slope);
    } else if (slope < 0.0) {
      t_lo = std::max(t_lo, slack / slope);
    } else if (slack < 0.0) {
      return false;
    }
    if (t_lo > t_hi) return false;
  }
  return true;
}

double exit_arc(const Polyline& path, const Eigen::MatrixX3d& A, const Eigen::VectorXd& b, double s_from) {
  for (std::size_t k = path.segment_at(s_from); k < path.segments(); ++k) {
    const double s0 = path.arc_at_waypoint(k), len = path.arc_at_waypoint(k + 1) - s0;
    if (!(len > 0.0)) continue;  // a repeated waypoint: nothing to cover
    const double t_from = std::clamp((s_from - s0) / len, 0.0, 1.0);
    double t_lo = 0.0, t_hi = 0.0;
    if (!clip_segment(A, b, 0.0, path.waypoint(k), path.waypoint(k + 1), t_from, t_lo, t_hi) || t_lo > t_from)
      return std::max(s_from, s0 + t_from * len);
    if (t_hi < 1.0) return std::max(s_from, s0 + t_hi * len);
  }
  return path.length();
}

}  // namespace topomap::polytope::detail
