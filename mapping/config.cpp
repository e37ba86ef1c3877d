#include "mapping/config.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace topomap::mapping {

namespace {

/// One table of (key, reader, writer) keeps load_config and to_yaml from drifting apart.
struct Field {
  std::function<void(MappingConfig&, const YAML::Node&)> read;
  std::function<void(const MappingConfig&, YAML::Emitter&)> write;
};

template <typename T>
Field scalar(T MappingConfig::*member) {
  return {[member](MappingConfig& c, const YAML::Node& n) { c.*member = n.as<T>(); },
          [member](const MappingConfig& c, YAML::Emitter& e) { e << c.*member; }};
}

Field vector3(Eigen::Vector3d MappingConfig::*member) {
  return {[member](MappingConfig& c, const YAML::Node& n) {
            if (!n.IsSequence() || n.size() != 3) throw std::invalid_argument("expected a list of 3 numbers");
            for (int k = 0; k < 3; ++k) (c.*member)(k) = n[static_cast<std::size_t>(k)].as<double>();
          },
          [member](const MappingConfig& c, YAML::Emitter& e) {
            e << YAML::Flow << YAML::BeginSeq << (c.*member).x() << (c.*member).y() << (c.*member).z()
              << YAML::EndSeq;
          }};
}

const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> table = {
      {"voxel_size", scalar(&MappingConfig::voxel_size)},
      {"box_min", vector3(&MappingConfig::box_min)},
      {"box_max", vector3(&MappingConfig::box_max)},
      {"exit_margin", scalar(&MappingConfig::exit_margin)},
      {"robot_radius", scalar(&MappingConfig::robot_radius)},
      {"min_point_range", scalar(&MappingConfig::min_point_range)},
      {"max_point_range", scalar(&MappingConfig::max_point_range)},
      {"neighbour_keyframes", scalar(&MappingConfig::neighbour_keyframes)},
      {"polytope_mode", scalar(&MappingConfig::polytope_mode)},
      {"polytope_radius_factor", scalar(&MappingConfig::polytope_radius_factor)},
      {"registration", scalar(&MappingConfig::registration)},
      {"odometry_voxel_size", scalar(&MappingConfig::odometry_voxel_size)},
      {"loop_closure", scalar(&MappingConfig::loop_closure)},
      {"loop_search_radius", scalar(&MappingConfig::loop_search_radius)},
      {"loop_drift_fraction", scalar(&MappingConfig::loop_drift_fraction)},
      {"loop_min_match_score", scalar(&MappingConfig::loop_min_match_score)},
      {"loop_min_keyframe_gap", scalar(&MappingConfig::loop_min_keyframe_gap)},
      {"loop_max_candidates", scalar(&MappingConfig::loop_max_candidates)},
      {"loop_max_fitness", scalar(&MappingConfig::loop_max_fitness)},
      {"loop_max_correspondence", scalar(&MappingConfig::loop_max_correspondence)},
      {"loop_loss", scalar(&MappingConfig::loop_loss)},
      {"loop_loss_scale", scalar(&MappingConfig::loop_loss_scale)},
      {"loop_reject_chi2", scalar(&MappingConfig::loop_reject_chi2)},
      {"odometry_sigma_translation", scalar(&MappingConfig::odometry_sigma_translation)},
      {"odometry_sigma_rotation", scalar(&MappingConfig::odometry_sigma_rotation)},
      {"loop_sigma_translation", scalar(&MappingConfig::loop_sigma_translation)},
      {"loop_sigma_rotation", scalar(&MappingConfig::loop_sigma_rotation)},
      {"solver_max_iterations", scalar(&MappingConfig::solver_max_iterations)},
      {"solver_threads", scalar(&MappingConfig::solver_threads)},
      {"connectivity_min_depth", scalar(&MappingConfig::connectivity_min_depth)},
  };
  return table;
}

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("configuration: ") + field + " " + rule);
}

}  // namespace

void MappingConfig::validate() const {
  require(voxel_size > 0.0, "voxel_size", "must be > 0 m");
  require((box_max - box_min).minCoeff() > 0.0, "box_max", "must exceed box_min on every axis");
  require(box_min.maxCoeff() < 0.0 && box_max.minCoeff() > 0.0, "box_min/box_max", "must contain the sensor");
  require(exit_margin >= 0.0, "exit_margin", "must be >= 0 m");
  require(robot_radius >= 0.0, "robot_radius", "must be >= 0 m");
  require(min_point_range >= 0.0 && max_point_range > min_point_range, "max_point_range",
          "must exceed min_point_range >= 0");
  require(neighbour_keyframes >= 0, "neighbour_keyframes", "must be >= 0");
  require(polytope_mode == "paper" || polytope_mode == "large", "polytope_mode", "must be paper or large");
  require(polytope_radius_factor > 0.5, "polytope_radius_factor", "must exceed 0.5");
  require(registration == "gicp" || registration == "icp", "registration", "must be gicp or icp");
  require(odometry_voxel_size > 0.0, "odometry_voxel_size", "must be > 0 m");
  require(loop_search_radius > 0.0, "loop_search_radius", "must be > 0 m");
  require(loop_drift_fraction >= 0.0 && loop_drift_fraction < 1.0, "loop_drift_fraction",
          "must be in [0, 1)");
  require(loop_min_match_score > 0.0 && loop_min_match_score <= 1.0, "loop_min_match_score",
          "must be in (0, 1]");
  require(loop_min_keyframe_gap >= 1, "loop_min_keyframe_gap", "must be >= 1");
  require(loop_max_candidates >= 1, "loop_max_candidates", "must be >= 1");
  require(loop_max_fitness > 0.0, "loop_max_fitness", "must be > 0 m^2");
  require(loop_max_correspondence > 0.0, "loop_max_correspondence", "must be > 0 m");
  require(loop_loss == "cauchy" || loop_loss == "huber" || loop_loss == "none", "loop_loss",
          "must be cauchy, huber or none");
  require(loop_loss_scale > 0.0, "loop_loss_scale", "must be > 0");
  require(loop_reject_chi2 >= 0.0, "loop_reject_chi2", "must be >= 0");
  require(odometry_sigma_translation > 0.0 && odometry_sigma_rotation > 0.0, "odometry_sigma_*",
          "must be > 0");
  require(loop_sigma_translation > 0.0 && loop_sigma_rotation > 0.0, "loop_sigma_*", "must be > 0");
  require(solver_max_iterations >= 1, "solver_max_iterations", "must be >= 1");
  require(solver_threads >= 1, "solver_threads", "must be >= 1");
  require(connectivity_min_depth >= 0.0, "connectivity_min_depth", "must be >= 0 m");
}

MappingConfig load_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  MappingConfig config;
  if (root.IsNull()) return config;
  if (!root.IsMap()) throw std::invalid_argument(path + ": expected a map of key: value");
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    const auto field = fields().find(key);
    const std::string where = path + ":" + std::to_string(item.first.Mark().line + 1) + ": ";
    if (field == fields().end()) throw std::invalid_argument(where + "unknown key '" + key + "'");
    try {
      field->second.read(config, item.second);
    } catch (const std::exception& e) {
      throw std::invalid_argument(where + "bad value for '" + key + "': " + e.what());
    }
  }
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return config;
}

std::string to_yaml(const MappingConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const auto& [key, field] : fields()) {
    out << YAML::Key << key << YAML::Value;
    field.write(config, out);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace topomap::mapping
