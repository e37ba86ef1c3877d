#include "mapping/config/config_table.hpp"

#include <cmath>
#include <cstdio>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace topomap::mapping::config_table {

std::string number_text(double value) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << value;
  return out.str();
}

std::string shortest_text(double value) {
  char text[40];
  int digits = 1;
  for (; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double back = 0.0;
    if (in >> back && back == value) break;
  }
  // "%.1g" writes 10 as "1e+01": an integer part is written out whole ("10", "80") below 1e16, where
  // that takes no more digits than the exact value has anyway.
  const double magnitude = std::fabs(value);
  if (std::isfinite(value) && magnitude >= 1.0 && magnitude < 1e16) {
    const int integer_digits = static_cast<int>(std::floor(std::log10(magnitude))) + 1;
    if (integer_digits > digits) std::snprintf(text, sizeof text, "%.*g", integer_digits, value);
  }
  return text;
}

using M = MappingConfig;

std::string interval(double lo, double hi, bool lo_open, bool hi_open) {
  return std::string(lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (hi_open ? ")" : "]");
}

std::string real_check(double value, double lo, double hi, const std::string& unit, bool lo_open,
                       bool hi_open) {
  const bool ok =
      std::isfinite(value) && (lo_open ? value > lo : value >= lo) && (hi_open ? value < hi : value <= hi);
  if (ok) return "";
  return "must be a finite number in " + interval(lo, hi, lo_open, hi_open) +
         (unit.empty() ? "" : " " + unit) + "; found " + number_text(value);
}

Field real(double M::*member, double lo, double hi, const std::string& unit, bool lo_open, bool hi_open) {
  return {[member](M& c, const YAML::Node& n) { c.*member = n.as<double>(); },
          [member](const M& c) { return shortest_text(c.*member); },
          [=](const M& c) { return real_check(c.*member, lo, hi, unit, lo_open, hi_open); }, unit,
          interval(lo, hi, lo_open, hi_open)};
}

Field integer(int M::*member, int lo, int hi, const std::string& unit) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {[member](M& c, const YAML::Node& n) { c.*member = n.as<int>(); },
          [member](const M& c) { return std::to_string(c.*member); },
          [=](const M& c) -> std::string {
            const int v = c.*member;
            if (v >= lo && v <= hi) return "";
            return "must be an integer in " + range + "; found " + std::to_string(v);
          },
          unit, "integer in " + range};
}

Field flag(bool M::*member) {
  return {[member](M& c, const YAML::Node& n) { c.*member = n.as<bool>(); },
          [member](const M& c) { return std::string(c.*member ? "true" : "false"); },
          [](const M&) { return std::string(); }, "", "true, false"};
}

Field corner(Eigen::Vector3d M::*member, double lo, double hi, bool lo_open, bool hi_open) {
  return {[member](M& c, const YAML::Node& n) {
            if (!n.IsSequence() || n.size() != 3) throw std::invalid_argument("expected a list of 3 numbers");
            for (int k = 0; k < 3; ++k) (c.*member)(k) = n[static_cast<std::size_t>(k)].as<double>();
          },
          [member](const M& c) {
            return "[" + shortest_text((c.*member).x()) + ", " + shortest_text((c.*member).y()) + ", " +
                   shortest_text((c.*member).z()) + "]";
          },
          [=](const M& c) -> std::string {
            for (int k = 0; k < 3; ++k) {
              const std::string why = real_check((c.*member)(k), lo, hi, "m", lo_open, hi_open);
              if (!why.empty()) return std::string("xyz").substr(static_cast<std::size_t>(k), 1) + " " + why;
            }
            return "";
          },
          "m", "each in " + interval(lo, hi, lo_open, hi_open)};
}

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

}  // namespace topomap::mapping::config_table
