#include "mapping/odometry/icp_registration.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace topomap::mapping {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

/// The normal equations of one Gauss-Newton step, summed over correspondences.
struct LinearSystem {
  Matrix6 JtJ = Matrix6::Zero();
  Vector6 Jtr = Vector6::Zero();
  std::size_t pairs = 0;
  void add(const LinearSystem& other) {
    JtJ += other.JtJ;
    Jtr += other.Jtr;
    pairs += other.pairs;
  }
};

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// Correspondences and the weighted normal equations for the scan points already moved to the map frame.
/// The perturbation is on the left, rotating about `centre` (the sensor's guessed position, map frame):
/// p' = c + exp(dx) (p - c), so d p' / d(rho, phi) = [I, -[p' - c]x]. About the map's origin instead, a
/// scan hundreds of metres away would see every tiny rotation paired with a translation hundreds of
/// times larger in dx, and |dx| would not fall under the convergence tolerance where the pose has settled.
LinearSystem build_system(const std::vector<Eigen::Vector3d>& moved, const Eigen::Vector3d& centre,
                          const VoxelHashMap& map, const IcpOptions& options) {
  const double max_d2 = options.max_correspondence * options.max_correspondence;
  const double k2 = options.kernel_scale * options.kernel_scale;
  // Inverse variances (IcpOptions::variances), 1 when pairs are not weighted: a plane pair's also holds
  // its voxel's spread about the plane, so only the point-to-point weight is the same for every pair.
  const double point_weight = options.variances ? 1.0 / options.variances->point_to_point : 1.0;
  const auto plane_weight = [&options](double normal_variance) {
    return options.variances ? 1.0 / (options.variances->range_noise + normal_variance) : 1.0;
  };
  // Deterministic: the same chunks summed in the same order whatever the threads do, so that a run
  // gives the same poses (and a map byte for byte) every time.
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, moved.size(), 256), LinearSystem(),
      [&](const tbb::blocked_range<std::size_t>& range, LinearSystem local) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const VoxelHashMap::Neighbour n = map.nearest(moved[i], max_d2);
          if (n.squared_distance < 0.0) continue;
          const Eigen::Vector3d r = moved[i] - n.point;
          Eigen::Matrix<double, 3, 6> J;
          J.leftCols<3>().setIdentity();
          J.rightCols<3>() = -skew(moved[i] - centre);
          if (n.normal.isZero()) {
            // A voxel whose points do not tell its shape is left out: on the far ground such voxels
            // hold a piece of one ring of an earlier scan, and pairs with the next scan's ring would
            // pull the motion back towards zero.
            if (!n.shaped) continue;
            // Point to point (a pole, a bush, an edge). Geman-McClure: rho(r) = (k^2 r^2 / 2) / (k^2 + r^2),
            // so the weight rho'(r) / r = (k^2 / (k^2 + r^2))^2.
            const double s = k2 / (k2 + r.squaredNorm());
            const double w = point_weight * s * s;
            local.JtJ.noalias() += w * J.transpose() * J;
            local.Jtr.noalias() += w * J.transpose() * r;
          } else {
            // Point to the voxel's plane, with the same kernel on the plane distance.
            const double d = n.normal.dot(r);
            const Eigen::Matrix<double, 1, 6> Jn = n.normal.transpose() * J;
            const double s = k2 / (k2 + d * d);
            const double w = plane_weight(n.normal_variance) * s * s;
            local.JtJ.noalias() += w * Jn.transpose() * Jn;
            local.Jtr.noalias() += w * d * Jn.transpose();
          }
          ++local.pairs;
        }
        return local;
      },
      [](LinearSystem a, const LinearSystem& b) {
        a.add(b);
        return a;
      });
}

Eigen::Isometry3d exp_se3_left(const Vector6& dx) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d phi = dx.tail<3>();
  const double angle = phi.norm();
  if (angle > 0.0) T.linear() = Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
  T.translation() = dx.head<3>();
  return T;
}

Eigen::Matrix3d normal_scatter(const std::vector<Eigen::Vector3d>& moved, const VoxelHashMap& map,
                               double max_correspondence) {
  constexpr std::size_t kSamples = 2000;  // enough for the 3x3 scatter; bounded cost per frame
  const std::size_t stride = std::max<std::size_t>(1, moved.size() / kSamples);
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < moved.size(); i += stride) {
    const VoxelHashMap::Neighbour n = map.nearest(moved[i], max_correspondence * max_correspondence);
    if (n.squared_distance < 0.0) continue;
    N += n.normal * n.normal.transpose();  // zero where the surface is not planar
  }
  return N;
}

}  // namespace

IcpResult icp_to_map(const std::vector<Eigen::Vector3d>& scan, const VoxelHashMap& map,
                     const Eigen::Isometry3d& guess, const IcpOptions& options) {
  IcpResult result;
  result.T_map_scan = guess;
  std::vector<Eigen::Vector3d> moved(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) moved[i] = guess * scan[i];
  const Eigen::Vector3d centre = guess.translation();
  if (scan.empty() || map.empty()) return result;
  double last_update = std::numeric_limits<double>::infinity();
  for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
    const LinearSystem system = build_system(moved, centre, map, options);
    result.correspondences = system.pairs;
    if (system.pairs < 6) return result;  // nothing to solve with: not converged
    const Vector6 dx = system.JtJ.ldlt().solve(-system.Jtr);
    if (!dx.allFinite()) return result;
    const Eigen::Isometry3d step =
        Eigen::Translation3d(centre) * exp_se3_left(dx) * Eigen::Translation3d(-centre);
    for (auto& p : moved) p = step * p;
    result.T_map_scan = step * result.T_map_scan;
    if ((result.T_map_scan.translation() - guess.translation()).norm() > options.max_motion) return result;
    last_update = dx.norm();
    if (last_update < options.convergence) {
      result.converged = true;
      break;
    }
  }
  result.iterations = std::min(result.iterations, options.max_iterations);
  // Correspondences that switch back and forth can keep the update above `convergence` for ever; an
  // estimate whose last update moved it less than `settled` has nonetheless settled.
  if (!result.converged && last_update < options.settled) result.converged = true;
  if (result.converged) {
    result.normal_scatter = normal_scatter(moved, map, options.max_correspondence);
    const Eigen::Vector3d ev =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(result.normal_scatter).eigenvalues();
    result.constraint_ratio = ev(2) > 0.0 ? std::max(0.0, ev(0)) / ev(2) : 0.0;
  }
  return result;
}

}  // namespace topomap::mapping
