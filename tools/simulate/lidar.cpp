#include "tools/simulate/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace topomap::simulate {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

LidarModel LidarModel::vlp16() {
  LidarModel model;
  model.name = "vlp16";
  for (int i = 0; i < 16; ++i) model.elevations.push_back((-15.0 + 2.0 * i) * kDeg);
  model.columns = 1800;
  model.max_range = 100.0;
  return model;
}

LidarModel LidarModel::hdl64() {
  LidarModel model;
  model.name = "hdl64";
  for (int i = 0; i < 32; ++i) model.elevations.push_back((2.0 - i / 3.0) * kDeg);
  for (int i = 0; i < 32; ++i) model.elevations.push_back((-8.83 - 0.5 * i) * kDeg);
  model.columns = 2000;
  model.max_range = 120.0;
  return model;
}

LidarModel LidarModel::by_name(const std::string& name) {
  if (name == "vlp16") return vlp16();
  if (name == "hdl64") return hdl64();
  throw std::invalid_argument("unknown lidar '" + name + "' (expected vlp16 or hdl64)");
}

std::vector<Eigen::Vector3d> LidarModel::ray_directions() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(rays_per_scan());
  for (int c = 0; c < columns; ++c) {
    const double azimuth = 2.0 * 3.14159265358979323846 * c / columns;
    for (const double elevation : elevations) {
      out.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                       std::sin(elevation));
    }
  }
  return out;
}

double reflectance(SurfaceLabel label) {
  switch (label) {
    case SurfaceLabel::ground:
      return 0.25;
    case SurfaceLabel::building:
      return 0.45;
    case SurfaceLabel::pole:
      return 0.6;
    case SurfaceLabel::trunk:
      return 0.3;
    case SurfaceLabel::crown:
      return 0.15;
    case SurfaceLabel::car:
      return 0.7;
  }
  return 0.0;
}

io::PointCloud cast_scan(const Bvh& world_mesh, const LidarModel& model,
                         const std::vector<Eigen::Vector3d>& ray_directions,
                         const Eigen::Isometry3d& T_world_lidar, Rng& rng) {
  io::PointCloud cloud;
  cloud.points.reserve(ray_directions.size() / 2);
  cloud.intensity.reserve(ray_directions.size() / 2);
  const Eigen::Vector3d origin = T_world_lidar.translation();
  const Eigen::Matrix3d R_world_lidar = T_world_lidar.linear();
  for (const Eigen::Vector3d& direction_lidar : ray_directions) {
    const Eigen::Vector3d direction_world = R_world_lidar * direction_lidar;
    const std::optional<Hit> hit = world_mesh.intersect(origin, direction_world, model.max_range);
    if (!hit) continue;
    const double range = hit->distance + model.range_noise * rng.normal();
    if (range < model.min_range || range > model.max_range) continue;
    const double cos_incidence = std::abs(world_mesh.normal(hit->triangle).dot(direction_world));
    cloud.points.push_back(range * direction_lidar);
    cloud.intensity.push_back(static_cast<float>(
        std::clamp(reflectance(world_mesh.triangle(hit->triangle).label) * cos_incidence, 0.0, 1.0)));
  }
  return cloud;
}

}  // namespace topomap::simulate
