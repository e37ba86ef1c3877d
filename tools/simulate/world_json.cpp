#include "tools/simulate/world_json.hpp"

#include "io/atomic_file.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace topomap::simulate {

namespace {

using nlohmann::json;

json ground_json(const GroundHeightfield& g) {
  json heights = json::array();
  for (int iy = 0; iy <= g.cells_y(); ++iy) {
    json row = json::array();
    for (int ix = 0; ix <= g.cells_x(); ++ix) row.push_back(g.vertex_height(ix, iy));
    heights.push_back(std::move(row));
  }
  json present = json::array();
  for (int iy = 0; iy < g.cells_y(); ++iy) {
    std::string row;
    for (int ix = 0; ix < g.cells_x(); ++ix) row.push_back(g.cell_present(ix, iy) ? '1' : '0');
    present.push_back(std::move(row));
  }
  return {{"type", "heightfield"},
          {"origin_xy", {g.origin_xy().x(), g.origin_xy().y()}},
          {"cell_size", g.cell_size()},
          {"cells_x", g.cells_x()},
          {"cells_y", g.cells_y()},
          {"triangulation", "cell (ix,iy) = triangles (v00,v10,v11) and (v00,v11,v01)"},
          {"vertex_heights", std::move(heights)},
          {"cells_present", std::move(present)}};
}

/// Every pass's ground with the frames that see it (first and last; none for a pass that only the path's
/// extension beyond the last pose reaches).
json grounds_json(const World& world) {
  json passes = json::array();
  for (std::size_t p = 0; p < world.grounds.size(); ++p) {
    json frames = nullptr;
    const auto& of = world.ground_of_pose;
    const auto first = std::find(of.begin(), of.end(), p);
    if (first != of.end()) {
      const auto last = std::find_if(first, of.end(), [p](std::uint32_t q) { return q != p; });
      frames = {first - of.begin(), last - of.begin() - 1};
    }
    passes.push_back(
        {{"begin_along",
          world.ground_begin_along[p] < -1e300 ? json(nullptr) : json(world.ground_begin_along[p])},
         {"frames", std::move(frames)},
         {"heightfield", ground_json(world.grounds[p])}});
  }
  return {{"passes", std::move(passes)},
          {"rule", "a frame's scan sees every object and the ground of its pass (frames [first, last])"}};
}

json objects_json(const World& world) {
  json objects = json::array();
  for (const BoxObject& b : world.boxes) {
    objects.push_back({{"type", "box"},
                       {"label", label_name(b.label)},
                       {"center_xy", {b.center_xy.x(), b.center_xy.y()}},
                       {"base_z", b.base_z},
                       {"size", {b.size.x(), b.size.y(), b.size.z()}},
                       {"yaw", b.yaw}});
  }
  for (const PoleObject& p : world.poles) {
    objects.push_back({{"type", "prism"},
                       {"label", "pole"},
                       {"center_xy", {p.center_xy.x(), p.center_xy.y()}},
                       {"base_z", p.base_z},
                       {"radius", p.radius},
                       {"height", p.height},
                       {"sides", kPoleSides}});
  }
  for (const TreeObject& t : world.trees) {
    objects.push_back(
        {{"type", "tree"},
         {"label", "tree"},
         {"center_xy", {t.center_xy.x(), t.center_xy.y()}},
         {"base_z", t.base_z},
         {"trunk", {{"radius", t.trunk_radius}, {"height", t.trunk_height}, {"sides", kTrunkSides}}},
         {"crown",
          {{"center_z", t.crown_center_z()},
           {"radius", t.crown_radius},
           {"mesh", "icosphere, 1 subdivision, 80 faces"}}}});
  }
  return objects;
}

}  // namespace

std::string label_name(SurfaceLabel label) {
  switch (label) {
    case SurfaceLabel::ground:
      return "ground";
    case SurfaceLabel::building:
      return "building";
    case SurfaceLabel::pole:
      return "pole";
    case SurfaceLabel::trunk:
      return "trunk";
    case SurfaceLabel::crown:
      return "crown";
    case SurfaceLabel::car:
      return "car";
  }
  return "unknown";
}

void write_world_json(const std::string& path, const World& world, const SequenceDescription& d) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  json elevations = json::array();
  for (double e : d.lidar.elevations) elevations.push_back(e * kDeg);
  const json doc = {
      {"frame", "world = lidar frame of the first simulated pose: x forward, y left, z up; metres, radians"},
      {"seed", d.seed},
      {"trajectory", {{"source", d.trajectory_source}, {"first_frame", d.first_frame}, {"frames", d.frames}}},
      {"sensor",
       {{"model", d.lidar.name},
        {"height_above_ground", d.sensor_height},
        {"elevations_deg", elevations},
        {"columns", d.lidar.columns},
        {"min_range", d.lidar.min_range},
        {"max_range", d.lidar.max_range},
        {"range_noise_std", d.lidar.range_noise},
        {"motion_distortion", false}}},
      {"surface_samples",
       {{"file", d.surface_file},
        {"spacing", d.surface_spacing},
        {"ground_within", d.surface_ground_radius},
        {"points", d.surface_points}}},
      {"odometry",
       {{"file", "poses_odometry.txt"},
        {"model",
         {{"scale_bias", d.drift.scale_bias},
          {"yaw_bias_rad_per_m", d.drift.yaw_bias},
          {"translation_noise", d.drift.translation_noise},
          {"yaw_noise", d.drift.yaw_noise},
          {"tilt_noise", d.drift.tilt_noise}}},
        {"kitti_translation_error_percent", d.drift_figures.translation_percent},
        {"kitti_rotation_error_deg_per_m", d.drift_figures.rotation_deg_per_m},
        {"kitti_segments", d.drift_figures.segments}}},
      {"ground", grounds_json(world)},
      {"objects", objects_json(world)}};
  io::write_file_atomically(path, doc.dump(1) + "\n");
}

}  // namespace topomap::simulate
