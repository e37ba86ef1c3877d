#include "mapping/config/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "mapping/config/config_table.hpp"

namespace topomap::mapping {

std::string to_string(OdometryMethod method) {
  return method == OdometryMethod::icp ? "icp" : "gicp";
}
std::string to_string(RegistrationMethod method) {
  return method == RegistrationMethod::icp ? "icp" : "gicp";
}
std::string to_string(LoopLoss loss) {
  switch (loss) {
    case LoopLoss::cauchy:
      return "cauchy";
    case LoopLoss::huber:
      return "huber";
    case LoopLoss::none:
      return "none";
  }
  return "none";
}

namespace {

using config_table::entries;

/// The first problem of `config` as (key, message), or an empty key.
std::pair<std::string, std::string> first_problem(const MappingConfig& config) {
  for (const auto& entry : entries()) {
    const std::string why = entry.field.check(config);
    if (!why.empty()) return {entry.key, why};
  }
  for (const auto& rule : config_table::cross_checks()) {
    const std::string why = rule.check(config);
    if (!why.empty()) return {rule.key, why};
  }
  return {"", ""};
}

const config_table::Entry* find_entry(const std::string& key) {
  for (const auto& entry : entries())
    if (entry.key == key) return &entry;
  return nullptr;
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

/// The valid values with the rules between keys ("[0, 10], below the distance ..."), shared by
/// to_commented_yaml and config_keys.
std::string range_text(const config_table::Entry& entry) {
  return entry.field.range + (entry.range_note.empty() ? "" : ", " + entry.range_note);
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
    const config_table::Entry* entry = find_entry(key);
    if (entry == nullptr) throw std::invalid_argument(where + "unknown key '" + key + "'");
    if (!where_of.emplace(key, where).second)
      throw std::invalid_argument(where + "'" + key + "' given twice (first at " +
                                  where_of[key].substr(0, where_of[key].size() - 2) + ")");
    try {
      entry->field.read(config, item.second);
    } catch (const std::exception& e) {
      throw std::invalid_argument(where + "bad value for '" + key + "': " + e.what());
    }
    const std::string why = entry->field.check(config);
    if (!why.empty()) throw std::invalid_argument(where + key + " " + why);
  }
  for (const auto& rule : config_table::cross_checks()) {
    const std::string why = rule.check(config);
    if (why.empty()) continue;
    const auto at = where_of.count(rule.key) ? where_of.find(rule.key) : where_of.find(rule.other);
    throw std::invalid_argument((at != where_of.end() ? at->second : path + ": ") + rule.key + " " + why);
  }
  return config;
}

std::string to_yaml(const MappingConfig& config) {
  std::string out;
  for (const auto& entry : entries()) out += entry.key + ": " + entry.field.text(config) + "\n";
  return out;
}

std::string to_commented_yaml(const MappingConfig& config) {
  const MappingConfig defaults;
  std::string out =
      "# topomap build configuration: every key, each after a comment giving its meaning, unit, valid\n"
      "# range and default (docs/config.md). A key left out keeps its default; an unknown key is an error.\n";
  std::string section;
  for (const auto& entry : entries()) {
    if (entry.section != section) {
      section = entry.section;
      out += "\n# --- " + section + "\n";
    }
    const std::string unit = entry.field.unit.empty() ? "" : "unit: " + entry.field.unit + "; ";
    out += "# " + entry.meaning + "\n#   " + unit + "range: " + range_text(entry) +
           "; default: " + entry.field.text(defaults) + "\n";
    out += entry.key + ": " + entry.field.text(config) + "\n";
  }
  return out;
}

std::vector<ConfigKeyInfo> config_keys() {
  const MappingConfig defaults;
  std::vector<ConfigKeyInfo> keys;
  for (const auto& entry : entries())
    keys.push_back({entry.section, entry.key, entry.meaning, entry.field.unit, range_text(entry),
                    entry.field.text(defaults)});
  return keys;
}

}  // namespace topomap::mapping
