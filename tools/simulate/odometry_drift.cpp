#include "tools/simulate/odometry_drift.hpp"

#include <cmath>
#include <stdexcept>

#include "tools/simulate/rng.hpp"
#include "tools/simulate/trajectory.hpp"

namespace topomap::simulate {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

Eigen::Isometry3d perturbed_step(const Eigen::Isometry3d& step, double scale, double yaw_bias,
                                 const DriftModel& model, Rng& rng) {
  const double d = step.translation().norm();
  const double root_d = std::sqrt(d);
  Eigen::Isometry3d out = step;
  out.translation() = (1.0 + scale) * step.translation() +
                      model.translation_noise * d * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
  const double yaw = yaw_bias * d + model.yaw_noise * root_d * rng.normal();
  const double roll = model.tilt_noise * root_d * rng.normal();
  const double pitch = model.tilt_noise * root_d * rng.normal();
  out.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix() *
      step.linear();
  return out;
}

}  // namespace

io::Poses simulate_odometry(const io::Poses& T_world_lidar_truth, const DriftModel& model,
                            std::uint64_t seed) {
  io::Poses out;
  if (T_world_lidar_truth.empty()) return out;
  Rng bias_rng = Rng::stream(seed, 1000);
  const double scale = model.scale_bias * bias_rng.uniform(0.7, 1.3) * bias_rng.sign();
  const double yaw_bias = model.yaw_bias * bias_rng.uniform(0.7, 1.3) * bias_rng.sign();
  Rng rng = Rng::stream(seed, 1001);
  out.reserve(T_world_lidar_truth.size());
  out.push_back(T_world_lidar_truth.front());
  for (std::size_t i = 1; i < T_world_lidar_truth.size(); ++i) {
    const Eigen::Isometry3d step = T_world_lidar_truth[i - 1].inverse() * T_world_lidar_truth[i];
    out.push_back(out.back() * perturbed_step(step, scale, yaw_bias, model, rng));
  }
  return out;
}

DriftFigures kitti_drift(const io::Poses& T_world_lidar_truth, const io::Poses& T_world_lidar_estimate) {
  if (T_world_lidar_truth.size() != T_world_lidar_estimate.size()) {
    throw std::invalid_argument("kitti_drift: trajectories differ in length");
  }
  const std::vector<double> distance = distance_along(T_world_lidar_truth);
  const double total = distance.empty() ? 0.0 : distance.back();
  std::vector<double> lengths;
  for (double length = 100.0; length <= 800.0 && length < total; length += 100.0) lengths.push_back(length);
  if (lengths.empty() && total > 0.0) lengths.push_back(0.5 * total);

  DriftFigures figures;
  double translation_sum = 0.0, rotation_sum = 0.0;
  for (std::size_t first = 0; first < distance.size(); first += 10) {
    std::size_t last = first;
    for (const double length : lengths) {
      while (last < distance.size() && distance[last] < distance[first] + length) ++last;
      if (last == distance.size()) break;
      const Eigen::Isometry3d truth = T_world_lidar_truth[first].inverse() * T_world_lidar_truth[last];
      const Eigen::Isometry3d estimate =
          T_world_lidar_estimate[first].inverse() * T_world_lidar_estimate[last];
      const Eigen::Isometry3d error = estimate.inverse() * truth;
      translation_sum += error.translation().norm() / length;
      rotation_sum += Eigen::AngleAxisd(error.linear()).angle() / length;
      ++figures.segments;
    }
  }
  if (figures.segments > 0) {
    figures.translation_percent = 100.0 * translation_sum / static_cast<double>(figures.segments);
    figures.rotation_deg_per_m = kRadToDeg * rotation_sum / static_cast<double>(figures.segments);
  }
  return figures;
}

}  // namespace topomap::simulate
