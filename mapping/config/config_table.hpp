#pragma once
/// \file
/// Internal (not installed; it speaks yaml-cpp): the one table of configuration keys. Each entry says how
/// its key is read from YAML, written as YAML text, range-checked, and described (meaning, unit, range);
/// load_config, to_yaml, to_commented_yaml, MappingConfig::validate and config_keys() all walk this table,
/// and docs/config.md is tested against it (tests/mapping/test_config_doc.cpp).

#include <yaml-cpp/yaml.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mapping/config/config.hpp"

namespace topomap::mapping::config_table {

/// How one key is read, written and checked.
struct Field {
  std::function<void(MappingConfig&, const YAML::Node&)> read;  ///< throws with what is wrong
  std::function<std::string(const MappingConfig&)> text;        ///< the value as YAML text ("0.3")
  std::function<std::string(const MappingConfig&)> check;       ///< "" or "must be ...; found ..."
  std::string unit;   ///< shown in docs and comments: "m", "points", "" when dimensionless
  std::string range;  ///< the valid values: "[0.01, 10]", "integer in [0, 100]", "icp, gicp"
};

struct Entry {
  std::string section;  ///< the group it belongs to ("Loop closure")
  std::string key;
  Field field;
  std::string meaning;     ///< one line, in the user's terms
  std::string range_note;  ///< a rule between keys, appended to the range ("above min_point_range")
};

/// Every key, in the order of config.yaml and docs/config.md.
const std::vector<Entry>& entries();

/// A rule between keys, blamed on `key` (the one a user would change).
struct CrossCheck {
  const char* key;
  const char* other;
  std::function<std::string(const MappingConfig&)> check;
};
const std::vector<CrossCheck>& cross_checks();

/// "[lo, hi]", "(lo, hi]", ... in plain digits.
std::string interval(double lo, double hi, bool lo_open, bool hi_open);
/// "" when `value` is finite and in the interval, else "must be a finite number in [lo, hi] UNIT; found V".
std::string real_check(double value, double lo, double hi, const std::string& unit, bool lo_open,
                       bool hi_open);

// The kinds of key. `unit` is named in the docs and comments (and, for real numbers, in range errors).
/// A real number in [lo, hi] (an open end where asked).
Field real(double MappingConfig::*member, double lo, double hi, const std::string& unit, bool lo_open = false,
           bool hi_open = false);
/// An integer in [lo, hi]; `unit` says what it counts.
Field integer(int MappingConfig::*member, int lo, int hi, const std::string& unit);
Field flag(bool MappingConfig::*member);
/// Each coordinate of a box corner in [lo, hi] metres (lidar frame); one end open, so that the box
/// contains the sensor.
Field corner(Eigen::Vector3d MappingConfig::*member, double lo, double hi, bool lo_open, bool hi_open);

/// One of a few names held as an enum (`to_string(E)` gives each name): parsed here, once, when the
/// configuration is read, so that the pipeline compares enums, never text. A name not in `values` is an
/// error listing the allowed ones.
template <typename E>
Field choice(E MappingConfig::*member, std::vector<E> values) {
  std::string list;
  for (const E v : values) list += (list.empty() ? "" : ", ") + to_string(v);
  return {[member, values, list](MappingConfig& c, const YAML::Node& n) {
            const std::string name = n.as<std::string>();
            for (const E v : values)
              if (to_string(v) == name) {
                c.*member = v;
                return;
              }
            throw std::invalid_argument("must be one of " + list + "; found '" + name + "'");
          },
          [member](const MappingConfig& c) { return to_string(c.*member); },
          [member, values, list](const MappingConfig& c) -> std::string {
            for (const E v : values)
              if (c.*member == v) return "";
            return "must be one of " + list + "; found the value " +
                   std::to_string(static_cast<int>(c.*member));
          },
          "", list};
}

/// A number as C++ prints it in the classic locale ("1e+300"), for messages.
std::string number_text(double value);
/// The shortest decimal text that reads back as exactly `value` ("0.3", not "0.29999999999999999").
std::string shortest_text(double value);

}  // namespace topomap::mapping::config_table
