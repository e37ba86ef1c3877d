#include "tests/support/synthetic_map.hpp"

#include <cmath>
#include <random>

#include "mapping/geometry/connectivity.hpp"
#include "mapping/geometry/map_geometry.hpp"

namespace topomap::mapping {

namespace {

Eigen::Isometry3d planar(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

/// Serpentine pose of keyframe k: rows alternate direction, heading along the row.
Eigen::Isometry3d true_pose(const SyntheticMapOptions& options, int k) {
  const int row = k / options.columns, step = k % options.columns;
  const bool backwards = row % 2 == 1;
  const int column = backwards ? options.columns - 1 - step : step;
  return planar(column * options.spacing_m, row * options.spacing_m, backwards ? M_PI : 0.0);
}

Keyframe make_keyframe(const SyntheticMapOptions& options, int k, std::mt19937& random) {
  Keyframe keyframe;
  keyframe.id = static_cast<KeyframeId>(k);
  keyframe.frame_index = static_cast<std::size_t>(5 * k);
  keyframe.time = 0.5 * k;
  keyframe.T_world_keyframe = true_pose(options, k);
  for (int i = 0; i < options.ray_planes; ++i) {
    const double angle = 2.0 * M_PI * (i + 0.5) / options.ray_planes;
    keyframe.points_local.emplace_back(options.ray_radius_m * std::cos(angle),
                                       options.ray_radius_m * std::sin(angle), 0.0);
  }
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  while (static_cast<int>(keyframe.points_local.size()) < options.ray_planes + options.extra_points) {
    const double z = unit(random), y = unit(random), x = unit(random);  // a fixed order of draws
    const Eigen::Vector3d p(x, y, z);
    const Eigen::Vector3d scaled = p.cwiseProduct(options.box_half_m) * 1.6;
    if ((scaled.cwiseAbs() - options.box_half_m).maxCoeff() > 0.1) keyframe.points_local.push_back(scaled);
  }
  return keyframe;
}

MapPolytope make_polytope(const SyntheticMapOptions& options, const Keyframe& keyframe) {
  MapPolytope polytope;
  polytope.id = keyframe.id;
  polytope.anchor = keyframe.id;
  polytope.box_min_local = -options.box_half_m;
  polytope.box_max_local = options.box_half_m;
  polytope.margin = 0.5;
  polytope.source_keyframes = {keyframe.id};
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
                               (corner & 4) ? 1.0 : -1.0);
    polytope.box_points_local.push_back(sign.cwiseProduct(options.box_half_m));
    polytope.star_vertices.push_back({PointRef::kBoxPoint, static_cast<std::uint32_t>(corner)});
  }
  for (std::uint32_t i = 0; i < keyframe.points_local.size(); ++i)
    polytope.star_vertices.push_back({keyframe.id, i});
  for (int face = 0; face < 6; ++face) {
    PlaneRef plane;
    plane.kind = PlaneRef::Kind::box;
    plane.box_face = face;
    polytope.planes.push_back(plane);
  }
  for (int i = 0; i < options.ray_planes; ++i) {
    PlaneRef plane;
    plane.kind = PlaneRef::Kind::ray;
    plane.offset_ref = {keyframe.id, static_cast<std::uint32_t>(i)};
    polytope.planes.push_back(plane);
  }
  return polytope;
}

}  // namespace

TopoMap make_synthetic_map(const SyntheticMapOptions& options) {
  TopoMap map;
  map.source =
      "synthetic serpentine " + std::to_string(options.columns) + " x " + std::to_string(options.rows);
  map.configuration_yaml = "synthetic:\n  spacing_m: " + std::to_string(options.spacing_m) + "\n";
  std::mt19937 random(options.seed);
  const int count = options.columns * options.rows;
  Eigen::Isometry3d odometry = Eigen::Isometry3d::Identity();
  for (int k = 0; k < count; ++k) {
    Keyframe keyframe = make_keyframe(options, k, random);
    if (k > 0) {
      const Eigen::Isometry3d motion = true_pose(options, k - 1).inverse() * true_pose(options, k);
      odometry = odometry * motion * planar(0.0, 0.0, options.drift_yaw_rad);
    }
    keyframe.T_world_keyframe_odometry = odometry;
    map.keyframes.push_back(std::move(keyframe));
  }
  for (const Keyframe& keyframe : map.keyframes) {
    map.polytopes.push_back(make_polytope(options, keyframe));
    rebuild_polytope(map, map.polytopes.back(), PoseSet::optimised);
  }
  update_connectivity(map, options.min_depth_m);
  return map;
}

}  // namespace topomap::mapping
