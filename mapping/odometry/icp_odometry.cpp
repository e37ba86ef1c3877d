#include "mapping/odometry/icp_odometry.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>

#include "mapping/odometry/icp_registration.hpp"
#include "mapping/odometry/voxel_filter.hpp"

namespace topomap::mapping {

namespace {

// The published method's constants (KISS-ICP): before any deviation is seen the threshold is 2 m;
// deviations under 0.1 m do not count; correspondences up to 3 sigma, Geman-McClure scale sigma / 3.
constexpr double kInitialThreshold = 2.0;  // m
constexpr double kMinDeviation = 0.1;      // m
constexpr double kCorrespondenceSigmas = 3.0;
constexpr double kKernelSigmas = 1.0 / 3.0;
/// Fewer registration points than this cannot be trusted to fix six degrees of freedom (a near-empty
/// scan): the frame is reported.
constexpr std::size_t kMinRegistrationPoints = 100;
/// Weakest over strongest translation constraint (icp_registration.hpp) below which the scan is called
/// degenerate. The simulated featureless corridor measures 0.003-0.011 (its normals' noise), the lowest
/// street frames 0.04 (simulated VLP-16 KITTI 00) and 0.10 (real KITTI, simulated HDL-64): about the
/// geometric middle (docs/algorithm.md).
constexpr double kMinConstraintRatio = 0.02;
/// Metres: the spread of a point-to-plane residual at the right pose, the lidar's range noise (KITTI's
/// HDL-64 is specified at 2 cm; a VLP-16 at 3 cm).
constexpr double kPlaneResidualSigma = 0.02;

/// The residual variances of the two kinds of pair (IcpOptions::PairVariances). A point-to-point pair's
/// residual at the right pose is the offset from the scan point to the nearest map sample, spread
/// uniformly over the map's sampling cell (edge `cell`, m): cell^2 / 12 per axis, at least the range
/// noise. Weighting by it keeps that sampling offset from biasing the motion where planes are plentiful
/// (with equal weights the first real KITTI pair tilted 0.1 deg, docs/benchmarks.md); where only
/// point-to-point pairs exist the weight cancels.
IcpOptions::PairVariances pair_variances(double cell) {
  const double noise = kPlaneResidualSigma * kPlaneResidualSigma;
  return {std::max(noise, cell * cell / 12.0), noise};
}

std::vector<Eigen::Vector3d> transformed(const std::vector<Eigen::Vector3d>& points,
                                         const Eigen::Isometry3d& T) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(T * p);
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Re-orthonormalises the rotation, which thousands of products would otherwise let drift.
Eigen::Isometry3d orthonormalised(const Eigen::Isometry3d& T) {
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::Quaterniond(T.rotation()).normalized().toRotationMatrix();
  return out;
}

}  // namespace

IcpOdometry::IcpOdometry(const MappingConfig& config)
    : voxel_size_(config.odometry_icp_voxel_size),
      min_range_(config.min_point_range),
      max_range_(config.max_point_range),
      map_(config.odometry_icp_voxel_size, static_cast<std::size_t>(config.odometry_max_points_per_voxel)),
      threshold_(kInitialThreshold, kMinDeviation, config.max_point_range) {}

IcpOdometry::Step IcpOdometry::register_scan(const std::vector<Eigen::Vector3d>& scan_local) {
  const auto start = std::chrono::steady_clock::now();
  // Registered at the map's own resolution, not KISS-ICP's coarser 1.5 voxels: the plane pairs need the
  // density (at 1.5 voxels the real KITTI pairs are up to 1.8 cm, 0.048 deg from GICP instead of 1.3 cm,
  // 0.033 deg; docs/benchmarks.md), and it costs half the registration's time.
  frame_ = voxel_downsample(scan_local, 0.5 * voxel_size_, min_range_, max_range_, &represented_);
  const std::vector<Eigen::Vector3d>& source = frame_;
  Step step;
  step.downsample_seconds = seconds_since(start);
  step.T_predicted = T_world_last_ * velocity_;
  step.T_world_scan = step.T_predicted;
  step.threshold = threshold_.threshold();
  if (scans_ == 0) return step;  // the first scan defines the world frame
  if (source.size() < kMinRegistrationPoints) {
    reject(step, "only " + std::to_string(source.size()) + " registration points in the scan (at least " +
                     std::to_string(kMinRegistrationPoints) + " are needed)");
    return step;
  }
  IcpOptions options;
  options.max_correspondence = kCorrespondenceSigmas * step.threshold;
  options.kernel_scale = kKernelSigmas * step.threshold;
  options.variances = pair_variances(0.5 * voxel_size_);
  const auto icp_start = std::chrono::steady_clock::now();
  const IcpResult r = icp_to_map(source, map_, step.T_predicted, options);
  step.registration_seconds = seconds_since(icp_start);
  step.iterations = r.iterations;
  if (!r.converged) {
    reject(step, "ICP did not converge (" + std::to_string(r.iterations) + " iterations, " +
                     std::to_string(r.correspondences) + " correspondences)");
  } else {
    step.T_world_scan = orthonormalised(r.T_map_scan);
    if (r.constraint_ratio < kMinConstraintRatio) {
      // Along each direction no surface observes, keep the predicted translation.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(r.normal_scatter);
      const double strongest = eig.eigenvalues()(2);
      Eigen::Matrix3d weak = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k)
        if (!(eig.eigenvalues()(k) >= kMinConstraintRatio * strongest))
          weak += eig.eigenvectors().col(k) * eig.eigenvectors().col(k).transpose();
      step.T_world_scan.translation() +=
          weak * (step.T_predicted.translation() - step.T_world_scan.translation());
      step.degenerate =
          "degenerate geometry: some direction of translation is observed by no surface "
          "(constraint ratio " +
          std::to_string(r.constraint_ratio) + ", a featureless corridor?); the prediction is kept along it";
    }
  }
  return step;
}

void IcpOdometry::reject(Step& step, const std::string& why) {
  step.registered = false;
  step.why = why;
  step.T_world_scan = step.T_predicted;
}

void IcpOdometry::commit(const Step& step) {
  if (step.registered && scans_ > 0) threshold_.update(step.T_predicted.inverse() * step.T_world_scan);
  velocity_ = scans_ > 0 ? T_world_last_.inverse() * step.T_world_scan : Eigen::Isometry3d::Identity();
  T_world_last_ = step.T_world_scan;
  const auto start = std::chrono::steady_clock::now();
  map_.add(transformed(frame_, step.T_world_scan), represented_);
  map_.crop(step.T_world_scan.translation(), max_range_);
  last_map_update_seconds_ = seconds_since(start);
  ++scans_;
}

}  // namespace topomap::mapping
