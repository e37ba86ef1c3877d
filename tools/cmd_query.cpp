// `topomap query MAP info|contains X Y Z|connected I J|path X1 Y1 Z1 X2 Y2 Z2 [--json]`: questions a
// planner asks of a map file. Negative answers (outside, unknown id, disconnected) are answers: exit 0.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mapping/map_file.hpp"
#include "mapping/map_query.hpp"
#include "mapping/map_query_report.hpp"
#include "tools/command_registry.hpp"

namespace {

namespace mp = topomap::mapping;

struct Options {
  std::string map;
  std::string question;
  std::vector<std::string> arguments;
  bool json = false;
};

double number(const std::string& text, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(std::string(what) + " is not a number: " + text);
  return v;
}

std::int64_t id(const std::string& text) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw std::invalid_argument("polytope id is not an integer: " + text);
  return v;
}

Eigen::Vector3d point(const std::vector<std::string>& a, std::size_t first) {
  return {number(a[first], "X"), number(a[first + 1], "Y"), number(a[first + 2], "Z")};
}

void need(const Options& o, std::size_t count, const char* usage) {
  if (o.arguments.size() != count) {
    throw std::invalid_argument("'" + o.question + "' takes " + std::to_string(count) +
                                " arguments: " + usage);
  }
}

int run(const Options& o) {
  const mp::TopoMap map = mp::load_map(o.map);
  const mp::MapIndex index(map);
  if (o.question == "info") {
    need(o, 0, "info");
    std::cout << (o.json ? "" : o.map + "\n") << mp::report_info(index, o.json);
  } else if (o.question == "contains") {
    need(o, 3, "contains X Y Z");
    std::cout << mp::report_contains(index, point(o.arguments, 0), o.json);
  } else if (o.question == "connected") {
    need(o, 2, "connected I J");
    std::cout << mp::report_connected(index, id(o.arguments[0]), id(o.arguments[1]), o.json);
  } else if (o.question == "path") {
    need(o, 6, "path X1 Y1 Z1 X2 Y2 Z2");
    std::cout << mp::report_path(index, point(o.arguments, 0), point(o.arguments, 3), o.json);
  } else {
    throw std::invalid_argument("unknown question '" + o.question + "' (info, contains, connected, path)");
  }
  return 0;
}

const bool registered = topomap::tools::register_command(
    {"query", "ask a map file: info, contains X Y Z, connected I J, path X1 Y1 Z1 X2 Y2 Z2", 60,
     [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       sub.add_option("map", opt->map, "map file written by topomap build")
           ->required()
           ->check(CLI::ExistingFile);
       sub.add_option("question", opt->question, "info | contains | connected | path")->required();
       sub.add_option("arguments", opt->arguments, "coordinates (metres, world frame) or polytope ids");
       sub.add_flag("--json", opt->json, "one JSON object instead of text");
       sub.allow_extras(false);
       // Coordinates may be negative: stop treating "-1.5" as an option once the question is given.
       sub.positionals_at_end(false);
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
