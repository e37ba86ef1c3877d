#pragma once
/// \file
/// A spinning multi-beam lidar: beam elevations, azimuth resolution, range limits and range noise.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "io/point_cloud.hpp"
#include "tools/simulate/bvh.hpp"
#include "tools/simulate/rng.hpp"

namespace topomap::simulate {

/// What the simulated sensor is. Scans are instantaneous (no motion during a revolution).
struct LidarModel {
  std::string name;
  std::vector<double> elevations;  ///< beam elevation angles, radians, positive up
  int columns = 1800;              ///< azimuth steps per revolution
  double min_range = 0.5;          ///< metres; nearer returns are dropped as real sensors do
  double max_range = 100.0;        ///< metres; rays hitting nothing nearer give no point
  double range_noise = 0.02;       ///< standard deviation of the Gaussian range error, metres

  /// Velodyne VLP-16: 16 beams from -15 to +15 deg every 2 deg, 0.2 deg azimuth steps, 100 m.
  static LidarModel vlp16();
  /// Velodyne HDL-64E as on KITTI: 32 beams from +2 to -8.33 deg every 1/3 deg and 32 from -8.83 to
  /// -24.33 deg every 1/2 deg, 0.18 deg azimuth steps, 120 m.
  static LidarModel hdl64();
  /// "vlp16" or "hdl64"; throws std::invalid_argument otherwise.
  static LidarModel by_name(const std::string& name);

  std::size_t rays_per_scan() const { return elevations.size() * static_cast<std::size_t>(columns); }
  /// Unit ray directions in the lidar frame (x forward, y left, z up), column by column.
  std::vector<Eigen::Vector3d> ray_directions() const;
};

/// Surface reflectance per label, in [0, 1], from which the intensity of a return is made.
double reflectance(SurfaceLabel label);

/// Casts one scan from the pose T_world_lidar through `world_mesh` (world frame). Returns points in the
/// lidar frame with intensity = reflectance * |cos(incidence)|; range noise is drawn from `rng`.
io::PointCloud cast_scan(const Bvh& world_mesh, const LidarModel& model,
                         const std::vector<Eigen::Vector3d>& ray_directions,
                         const Eigen::Isometry3d& T_world_lidar, Rng& rng);

}  // namespace topomap::simulate
