#include "polytope/enlarge.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace topomap::polytope {

namespace {
/// The inscribed ellipsoid is shrunk to at most this fraction of its support distance (dimensionless), and
/// never below kMinEllipsoidScale of its inertia size: a point on a plane would give no tangent plane.
constexpr double kInscribedFraction = 0.999;
constexpr double kMinEllipsoidScale = 1e-6;
/// A tangent plane closer to the query than the margin plus this (metres) is replaced by the point's ray
/// plane, which keeps the query inside by the point's own distance.
constexpr double kTangentSlack_m = 1e-9;
}  // namespace

Ellipsoid inertia_ellipsoid(const Planes& planes, const std::vector<Eigen::Vector3d>& vertices,
                            const std::vector<std::vector<int>>& faces) {
  // Moments of the solid from tetrahedra (apex: first vertex) over the fan-triangulated faces.
  const Eigen::Vector3d apex = vertices.front();
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& face : faces)
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      const Eigen::Vector3d& a = vertices[face[0]];
      const Eigen::Vector3d& b = vertices[face[k]];
      const Eigen::Vector3d& c = vertices[face[k + 1]];
      const double v = (a - apex).dot((b - apex).cross(c - apex)) / 6.0;
      const Eigen::Vector3d sum = apex + a + b + c;
      volume += v;
      first += v * sum / 4.0;
      second += v / 20.0 *
                (apex * apex.transpose() + a * a.transpose() + b * b.transpose() + c * c.transpose() +
                 sum * sum.transpose());
    }
  Ellipsoid e;
  if (!(volume > 0.0)) return e;
  e.centre = first / volume;
  const Eigen::Matrix3d covariance = second / volume - e.centre * e.centre.transpose();
  Eigen::LLT<Eigen::Matrix3d> llt(5.0 * covariance);
  e.L = llt.info() == Eigen::Success ? Eigen::Matrix3d(llt.matrixL()) : Eigen::Matrix3d::Identity();
  double scale = 1.0;  // the support of the ellipsoid along a_i is a_i.c + |L^T a_i|
  for (const Plane& p : planes)
    scale = std::min(scale, (p.offset - p.n.dot(e.centre)) / (e.L.transpose() * p.n).norm());
  e.L *= kInscribedFraction * std::max(scale, kMinEllipsoidScale);
  return e;
}

Planes separating_planes(const Ellipsoid& ellipsoid, const std::vector<Eigen::Vector3d>& points_local,
                         const std::vector<PointRef>& refs, const std::vector<int>& obstacles, double margin,
                         Planes planes, double cut_tolerance) {
  const Eigen::Matrix3d L_inv = ellipsoid.L.inverse();
  std::vector<std::pair<double, int>> by_distance;  // distance in the ellipsoid's unit-ball frame
  for (int j : obstacles)
    by_distance.emplace_back((L_inv * (points_local[j] - ellipsoid.centre)).squaredNorm(), j);
  std::sort(by_distance.begin(), by_distance.end());
  for (const auto& [distance, j] : by_distance) {
    const Eigen::Vector3d& o = points_local[j];
    bool cut_off = false;
    for (const Plane& p : planes) cut_off = cut_off || p.signed_distance(o) >= -cut_tolerance;
    if (cut_off) continue;
    // Tangent plane of the ellipsoid grown to pass through o: normal L^-T L^-1 (o - c).
    Plane plane;
    plane.n = (L_inv.transpose() * (L_inv * (o - ellipsoid.centre))).normalized();
    plane.offset = plane.n.dot(o);
    plane.source.kind = PlaneSource::Kind::fixed;
    if (plane.offset < margin + kTangentSlack_m) {
      plane.n = o.normalized();
      plane.offset = o.norm();
      plane.source.kind = PlaneSource::Kind::ray;
    }
    plane.source.fixed_normal = plane.n;
    plane.source.offset_ref = refs[j];
    planes.push_back(plane);
  }
  return planes;
}

}  // namespace topomap::polytope
