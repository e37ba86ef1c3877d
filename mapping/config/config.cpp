#include "mapping/config/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <locale>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace topomap::mapping {

namespace {

std::string number_text(double value) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << value;
  return out.str();
}

/// The shortest decimal text that reads back as exactly `value` ("0.3", not "0.29999999999999999"), so
/// config.yaml shows what a person would have written and still round-trips bit for bit.
std::string shortest_text(double value) {
  char text[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double back = 0.0;
    if (in >> back && back == value) break;
  }
  return text;
}

/// One table of (key, reader, writer, range check) keeps load_config, to_yaml and validate from drifting
/// apart. `check` returns "" or what is wrong, in the user's terms ("must be ...; found ...").
struct Field {
  std::function<void(MappingConfig&, const YAML::Node&)> read;
  std::function<void(const MappingConfig&, YAML::Emitter&)> write;
  std::function<std::string(const MappingConfig&)> check;
};

/// The check of a real number: finite and in [lo, hi] (with an open end where asked).
std::string real_check(double value, double lo, double hi, const std::string& unit, bool lo_open = false,
                       bool hi_open = false) {
  const bool ok =
      std::isfinite(value) && (lo_open ? value > lo : value >= lo) && (hi_open ? value < hi : value <= hi);
  if (ok) return "";
  return "must be a finite number in " + std::string(lo_open ? "(" : "[") + number_text(lo) + ", " +
         number_text(hi) + (hi_open ? ")" : "]") + (unit.empty() ? "" : " " + unit) + "; found " +
         number_text(value);
}

Field real(double MappingConfig::*member, double lo, double hi, const std::string& unit, bool lo_open = false,
           bool hi_open = false) {
  return {[member](MappingConfig& c, const YAML::Node& n) { c.*member = n.as<double>(); },
          [member](const MappingConfig& c, YAML::Emitter& e) { e << shortest_text(c.*member); },
          [=](const MappingConfig& c) { return real_check(c.*member, lo, hi, unit, lo_open, hi_open); }};
}

Field integer(int MappingConfig::*member, int lo, int hi) {
  return {[member](MappingConfig& c, const YAML::Node& n) { c.*member = n.as<int>(); },
          [member](const MappingConfig& c, YAML::Emitter& e) { e << c.*member; },
          [=](const MappingConfig& c) -> std::string {
            const int v = c.*member;
            if (v >= lo && v <= hi) return "";
            return "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]; found " +
                   std::to_string(v);
          }};
}

Field flag(bool MappingConfig::*member) {
  return {[member](MappingConfig& c, const YAML::Node& n) { c.*member = n.as<bool>(); },
          [member](const MappingConfig& c, YAML::Emitter& e) { e << c.*member; },
          [](const MappingConfig&) { return std::string(); }};
}

Field choice(std::string MappingConfig::*member, std::vector<std::string> options) {
  return {[member](MappingConfig& c, const YAML::Node& n) { c.*member = n.as<std::string>(); },
          [member](const MappingConfig& c, YAML::Emitter& e) { e << c.*member; },
          [member, options](const MappingConfig& c) -> std::string {
            std::string list;
            for (const auto& o : options) {
              if (c.*member == o) return "";
              list += (list.empty() ? "" : " | ") + o;
            }
            return "must be one of " + list + "; found '" + c.*member + "'";
          }};
}

/// Each coordinate of a box corner in [lo, hi] metres (lidar frame); one end open, so that the box
/// contains the sensor.
Field corner(Eigen::Vector3d MappingConfig::*member, double lo, double hi, bool lo_open, bool hi_open) {
  return {[member](MappingConfig& c, const YAML::Node& n) {
            if (!n.IsSequence() || n.size() != 3) throw std::invalid_argument("expected a list of 3 numbers");
            for (int k = 0; k < 3; ++k) (c.*member)(k) = n[static_cast<std::size_t>(k)].as<double>();
          },
          [member](const MappingConfig& c, YAML::Emitter& e) {
            e << YAML::Flow << YAML::BeginSeq << shortest_text((c.*member).x())
              << shortest_text((c.*member).y()) << shortest_text((c.*member).z()) << YAML::EndSeq;
          },
          [=](const MappingConfig& c) -> std::string {
            for (int k = 0; k < 3; ++k) {
              const std::string why = real_check((c.*member)(k), lo, hi, "m", lo_open, hi_open);
              if (!why.empty()) return std::string("xyz").substr(static_cast<std::size_t>(k), 1) + " " + why;
            }
            return "";
          }};
}

using M = MappingConfig;
constexpr double kLongest = 1000.0;  // metres: no lidar measures farther; larger boxes overflow nothing but
                                     // are typos

const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> table = {
      {"voxel_size", real(&M::voxel_size, 0.01, 10.0, "m")},
      {"box_min", corner(&M::box_min, -kLongest, 0.0, false, true)},
      {"box_max", corner(&M::box_max, 0.0, kLongest, true, false)},
      {"exit_margin", real(&M::exit_margin, 0.0, 100.0, "m")},
      {"robot_radius", real(&M::robot_radius, 0.0, 10.0, "m")},
      {"min_point_range", real(&M::min_point_range, 0.0, 100.0, "m")},
      {"max_point_range", real(&M::max_point_range, 0.1, 10000.0, "m")},
      {"neighbour_keyframes", integer(&M::neighbour_keyframes, 0, 100)},
      {"polytope_mode", choice(&M::polytope_mode, {"paper", "large"})},
      {"polytope_radius_factor", real(&M::polytope_radius_factor, 0.5, 100.0, "", true)},
      {"keyframe_min_points", integer(&M::keyframe_min_points, 0, 10000000)},
      {"keyframe_min_azimuth_coverage", real(&M::keyframe_min_azimuth_coverage, 0.0, 1.0, "")},
      {"registration", choice(&M::registration, {"gicp", "icp"})},
      {"odometry", choice(&M::odometry, {"icp", "gicp"})},
      {"odometry_voxel_size", real(&M::odometry_voxel_size, 0.01, 10.0, "m")},
      {"odometry_icp_voxel_size", real(&M::odometry_icp_voxel_size, 0.05, 10.0, "m")},
      {"odometry_max_points_per_voxel", integer(&M::odometry_max_points_per_voxel, 1, 1000)},
      {"odometry_max_speed", real(&M::odometry_max_speed, 0.0, 1000.0, "m/s", true)},
      {"odometry_max_consecutive_failures", integer(&M::odometry_max_consecutive_failures, 1, 1000000)},
      {"loop_closure", flag(&M::loop_closure)},
      {"loop_search_radius", real(&M::loop_search_radius, 0.1, kLongest, "m")},
      {"loop_drift_fraction", real(&M::loop_drift_fraction, 0.0, 1.0, "", false, true)},
      {"loop_min_match_score", real(&M::loop_min_match_score, 0.0, 1.0, "", true)},
      {"loop_min_keyframe_gap", integer(&M::loop_min_keyframe_gap, 1, 1000000)},
      {"loop_max_candidates", integer(&M::loop_max_candidates, 1, 100)},
      {"loop_max_fitness", real(&M::loop_max_fitness, 0.0, 100.0, "m^2")},
      {"loop_max_correspondence", real(&M::loop_max_correspondence, 0.0, 100.0, "m", true)},
      {"loop_inlier_distance", real(&M::loop_inlier_distance, 0.0, 10.0, "m", true)},
      {"loop_min_inlier_ratio", real(&M::loop_min_inlier_ratio, 0.0, 1.0, "", true)},
      {"loop_max_inlier_rmse", real(&M::loop_max_inlier_rmse, 0.0, 10.0, "m", true)},
      {"loop_max_verifications", integer(&M::loop_max_verifications, 1, 100)},
      {"loop_max_exhaustive", integer(&M::loop_max_exhaustive, 0, 100)},
      {"loop_descriptor", flag(&M::loop_descriptor)},
      {"descriptor_rings", integer(&M::descriptor_rings, 2, 200)},
      {"descriptor_sectors", integer(&M::descriptor_sectors, 4, 720)},
      {"descriptor_max_range", real(&M::descriptor_max_range, 1.0, kLongest, "m")},
      {"descriptor_sensor_height", real(&M::descriptor_sensor_height, -10.0, 10.0, "m")},
      {"loop_descriptor_neighbours", integer(&M::loop_descriptor_neighbours, 1, 1000)},
      {"loop_descriptor_max_distance", real(&M::loop_descriptor_max_distance, 0.0, 1.0, "")},
      {"loop_descriptor_search_xy", real(&M::loop_descriptor_search_xy, 0.0, 100.0, "m")},
      {"loop_loss", choice(&M::loop_loss, {"cauchy", "huber", "none"})},
      {"loop_loss_scale", real(&M::loop_loss_scale, 0.0, 1e6, "", true)},
      {"loop_reject_chi2", real(&M::loop_reject_chi2, 0.0, 1e12, "")},
      {"odometry_sigma_translation", real(&M::odometry_sigma_translation, 1e-6, 100.0, "m")},
      {"odometry_sigma_rotation", real(&M::odometry_sigma_rotation, 1e-6, 3.15, "rad")},
      {"loop_sigma_translation", real(&M::loop_sigma_translation, 1e-6, 100.0, "m")},
      {"loop_sigma_rotation", real(&M::loop_sigma_rotation, 1e-6, 3.15, "rad")},
      {"solver_max_iterations", integer(&M::solver_max_iterations, 1, 10000)},
      {"solver_threads", integer(&M::solver_threads, 1, 256)},
      {"connectivity_min_depth", real(&M::connectivity_min_depth, 0.0, 10.0, "m")},
  };
  return table;
}

/// A rule between keys, blamed on `key` (the one a user would change).
struct CrossCheck {
  const char* key;
  const char* other;
  std::function<std::string(const MappingConfig&)> check;
};

const std::vector<CrossCheck>& cross_checks() {
  static const std::vector<CrossCheck> table = {
      {"max_point_range", "min_point_range",
       [](const M& c) -> std::string {
         if (c.max_point_range > c.min_point_range) return "";
         return "must exceed min_point_range (" + number_text(c.min_point_range) + " m); found " +
                number_text(c.max_point_range) + " m";
       }},
      // The generator keeps every plane robot_radius away from the sensor: a box face nearer than that
      // leaves no polytope at all.
      {"robot_radius", "box_min",
       [](const M& c) -> std::string {
         const double room = std::min((-c.box_min).minCoeff(), c.box_max.minCoeff());
         if (c.robot_radius < room) return "";
         return "must be less than the distance from the sensor to the nearest box face (" +
                number_text(room) + " m); found " + number_text(c.robot_radius) + " m";
       }},
      // Points nearer than min_point_range are ignored: were the whole box nearer, the polytope would be
      // the box, drawn on no point at all.
      {"min_point_range", "box_min",
       [](const M& c) -> std::string {
         const double room = std::min((-c.box_min).minCoeff(), c.box_max.minCoeff());
         if (c.min_point_range < room) return "";
         return "must be less than the distance from the sensor to the nearest box face (" +
                number_text(room) + " m); found " + number_text(c.min_point_range) + " m";
       }},
  };
  return table;
}

/// The first problem of `config` as (key, message), or an empty key.
std::pair<std::string, std::string> first_problem(const MappingConfig& config) {
  for (const auto& [key, field] : fields()) {
    const std::string why = field.check(config);
    if (!why.empty()) return {key, why};
  }
  for (const auto& rule : cross_checks()) {
    const std::string why = rule.check(config);
    if (!why.empty()) return {rule.key, why};
  }
  return {"", ""};
}

/// "FILE:LINE: " (or "FILE: " when the YAML library gives no place).
std::string place(const std::string& path, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return path + ": ";
  return path + ":" + std::to_string(mark.line + 1) + ": ";
}

YAML::Node parse_file(const std::string& path) {
  try {
    io::require_regular_file(path, "configuration");
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the configuration: " + std::strerror(errno));
  try {
    return YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(place(path, e.mark) + "not valid YAML: " + e.msg);
  }
}

}  // namespace

void MappingConfig::validate() const {
  const auto [key, why] = first_problem(*this);
  if (!key.empty()) throw std::invalid_argument("configuration: " + key + " " + why);
}

MappingConfig load_config(const std::string& path) {
  const YAML::Node root = parse_file(path);
  MappingConfig config;
  if (root.IsNull()) return config;
  if (!root.IsMap()) throw std::invalid_argument(place(path, root.Mark()) + "expected a map of key: value");
  std::map<std::string, std::string> where_of;  // key -> "FILE:LINE: "
  for (const auto& item : root) {
    const std::string where = place(path, item.first.Mark());
    if (!item.first.IsScalar()) throw std::invalid_argument(where + "a key must be a plain name");
    const std::string key = item.first.Scalar();
    const auto field = fields().find(key);
    if (field == fields().end()) throw std::invalid_argument(where + "unknown key '" + key + "'");
    if (!where_of.emplace(key, where).second)
      throw std::invalid_argument(where + "'" + key + "' given twice (first at " +
                                  where_of[key].substr(0, where_of[key].size() - 2) + ")");
    try {
      field->second.read(config, item.second);
    } catch (const std::exception& e) {
      throw std::invalid_argument(where + "bad value for '" + key + "': " + e.what());
    }
    const std::string why = field->second.check(config);
    if (!why.empty()) throw std::invalid_argument(where + key + " " + why);
  }
  for (const auto& rule : cross_checks()) {
    const std::string why = rule.check(config);
    if (why.empty()) continue;
    const auto at = where_of.count(rule.key) ? where_of.find(rule.key) : where_of.find(rule.other);
    throw std::invalid_argument((at != where_of.end() ? at->second : path + ": ") + rule.key + " " + why);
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
