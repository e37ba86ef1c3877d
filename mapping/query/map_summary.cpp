#include "mapping/query/map_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>

namespace topomap::mapping {
namespace {

/// A YAML scalar as the JSON value it reads as: a boolean, a number, else text.
nlohmann::json scalar_json(const YAML::Node& node) {
  bool flag = false;
  double number = 0.0;
  if (YAML::convert<bool>::decode(node, flag)) return flag;
  if (YAML::convert<double>::decode(node, number)) return number;
  return node.Scalar();
}

nlohmann::json yaml_json(const YAML::Node& node) {
  if (node.IsSequence()) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& item : node) list.push_back(yaml_json(item));
    return list;
  }
  if (node.IsMap()) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& entry : node) object[entry.first.Scalar()] = yaml_json(entry.second);
    return object;
  }
  return node.IsScalar() ? scalar_json(node) : nlohmann::json();
}

/// The configuration text stored in the map, as JSON; a map without one (or with text that is not a YAML
/// mapping) gives an empty object rather than an error: info must still describe the rest.
nlohmann::json configuration_json(const std::string& yaml) {
  try {
    const YAML::Node root = YAML::Load(yaml);
    return root.IsMap() ? yaml_json(root) : nlohmann::json::object();
  } catch (const YAML::Exception&) {
    return nlohmann::json::object();
  }
}

}  // namespace

MapSummary summarise(const TopoMap& map) {
  MapSummary s;
  s.configuration = configuration_json(map.configuration_yaml);
  bool any = false;
  auto grow = [&](const Eigen::Vector3d& p) {
    s.extent_min = any ? s.extent_min.cwiseMin(p) : p;
    s.extent_max = any ? s.extent_max.cwiseMax(p) : p;
    any = true;
  };
  for (const MapPolytope& p : map.polytopes) {
    if (p.vertices_world.empty()) continue;
    grow(p.aabb_min);
    grow(p.aabb_max);
  }
  for (std::size_t k = 0; k < map.keyframes.size(); ++k) {
    const Keyframe& kf = map.keyframes[k];
    grow(kf.T_world_keyframe.translation());
    if (k > 0)
      s.trajectory_length_m +=
          (kf.T_world_keyframe.translation() - map.keyframes[k - 1].T_world_keyframe.translation()).norm();
  }
  if (!map.keyframes.empty()) {
    s.first_frame = map.keyframes.front().frame_index;
    s.last_frame = map.keyframes.back().frame_index;
    s.duration_s = map.keyframes.back().time - map.keyframes.front().time;
  }
  return s;
}

std::string configuration_text(const nlohmann::json& configuration) {
  std::ostringstream out;
  const char* keys[] = {"polytope_mode", "polytope_radius_factor", "voxel_size",   "box_min",
                        "box_max",       "robot_radius",           "registration", "loop_closure"};
  for (const char* key : keys) {
    if (!configuration.contains(key)) continue;
    const nlohmann::json& value = configuration[key];
    out << (out.tellp() > 0 ? ", " : "") << key << " "
        << (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return out.str().empty() ? "not recorded" : out.str();
}

}  // namespace topomap::mapping
