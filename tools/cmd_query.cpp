// `topomap query MAP info|contains X Y Z|connected I J|path X1 Y1 Z1 X2 Y2 Z2|corridor X1 Y1 Z1 X2 Y2 Z2|
// polytope ID [--json] [--poses optimised|odometry]`: questions a planner asks of a map file. Negative
// answers (outside, unknown id, disconnected) are answers: exit 0; only `polytope ID` refuses an id the map
// does not hold, since there is no polytope to describe.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/query/map_json.hpp"
#include "mapping/query/map_query.hpp"
#include "mapping/query/map_query_corridor.hpp"
#include "mapping/query/map_query_report.hpp"
#include "tools/command_registry.hpp"

namespace {

namespace mp = topomap::mapping;

struct Options {
  std::string map;
  std::string question;
  std::vector<std::string> arguments;
  bool json = false;
  std::string poses = "optimised";
  /// What CLI11 took for unknown options: "-inf" and "-nan" look like the short option -i / -n.
  std::vector<std::string> extras;
};

/// A coordinate argument: a whole finite decimal number (metres, world frame). `name` is its place in the
/// question's usage ("X", "Y2", ...).
double number(const std::string& question, const std::string& text, const std::string& name) {
  // strtod, not stod: an underflow ("1e-400") is a finite 0 here, an overflow is +-HUGE_VAL (Inf).
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw std::invalid_argument("'" + question + "': " + name + " is '" + text +
                                "', not a number; expected a coordinate in metres (world frame)");
  }
  if (!std::isfinite(v)) {
    throw std::invalid_argument("'" + question + "': " + name + " is '" + text +
                                "', not a finite number; expected a coordinate in metres (world frame)");
  }
  return v;
}

/// A polytope id argument: a whole integer. Negative or too large ids are answered as unknown.
std::int64_t id(const std::string& question, const std::string& text, const std::string& name) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) {
    throw std::invalid_argument("'" + question + "': " + name + " is '" + text +
                                "', not a polytope id; expected a whole number (see 'query MAP info')");
  }
  return v;
}

/// The ID of `polytope ID`: a whole number from 0 (checked against the map's size once it is read).
mp::PolytopeId polytope_id(const Options& o) {
  const std::int64_t v = id(o.question, o.arguments[0], "ID");
  if (v < 0 || v > static_cast<std::int64_t>(std::numeric_limits<mp::PolytopeId>::max())) {
    throw std::invalid_argument(
        "'polytope': ID is '" + o.arguments[0] +
        "', not a polytope id; expected a whole number from 0 (see 'query MAP info')");
  }
  return static_cast<mp::PolytopeId>(v);
}

Eigen::Vector3d point(const Options& o, std::size_t first, const std::string& suffix) {
  return {number(o.question, o.arguments[first], "X" + suffix),
          number(o.question, o.arguments[first + 1], "Y" + suffix),
          number(o.question, o.arguments[first + 2], "Z" + suffix)};
}

void need(const Options& o, std::size_t count, const char* usage) {
  if (o.arguments.size() != count) {
    std::string given;
    for (const std::string& a : o.arguments) given += " " + a;
    throw std::invalid_argument("'" + o.question + "' takes " + std::to_string(count) + " arguments (" +
                                usage + "), but " + std::to_string(o.arguments.size()) +
                                (o.arguments.size() == 1 ? " was" : " were") + " given" +
                                (given.empty() ? "" : ":" + given));
  }
}

/// Refuses what CLI11 left over: a number (necessarily "-inf", "-nan" or the like) as a non-finite
/// coordinate, anything else as an unknown option.
void refuse_extras(const Options& o) {
  if (o.extras.empty()) return;
  const std::string& text = o.extras.front();
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size()) {
    throw std::invalid_argument("'" + o.question + "': an argument is '" + text +
                                "', not a finite number; expected a coordinate in metres (world frame)");
  }
  throw std::invalid_argument("unknown option or argument '" + text +
                              "'; expected --json, --poses or the question's " +
                              "arguments (see topomap query --help)");
}

int run(const Options& o) {
  refuse_extras(o);
  // The question and its arguments are checked before the map is read: a typo costs no load.
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  std::int64_t i = 0, j = 0;
  mp::PolytopeId polytope = 0;
  const mp::PoseSet poses = mp::parse_pose_set(o.poses, "--poses");
  if (o.question == "info") {
    need(o, 0, "info");
  } else if (o.question == "contains") {
    need(o, 3, "contains X Y Z");
    from = point(o, 0, "");
  } else if (o.question == "connected") {
    need(o, 2, "connected I J");
    i = id(o.question, o.arguments[0], "I");
    j = id(o.question, o.arguments[1], "J");
  } else if (o.question == "path") {
    need(o, 6, "path X1 Y1 Z1 X2 Y2 Z2");
    from = point(o, 0, "1");
    to = point(o, 3, "2");
  } else if (o.question == "corridor") {
    need(o, 6, "corridor X1 Y1 Z1 X2 Y2 Z2");
    from = point(o, 0, "1");
    to = point(o, 3, "2");
  } else if (o.question == "polytope") {
    need(o, 1, "polytope ID");
    polytope = polytope_id(o);
  } else {
    throw std::invalid_argument("unknown question '" + o.question +
                                "'; expected info, contains X Y Z, connected I J, path X1 Y1 Z1 X2 Y2 Z2, "
                                "corridor X1 Y1 Z1 X2 Y2 Z2 or polytope ID");
  }
  // Containment, connectivity and paths are those of the optimised map (its overlap graph).
  if (poses == mp::PoseSet::odometry && o.question != "polytope") {
    throw std::invalid_argument("--poses odometry applies to 'polytope ID' only; '" + o.question +
                                "' answers on the optimised map");
  }
  topomap::io::require_regular_file(o.map, "map");
  const mp::TopoMap map = mp::load_map(o.map);
  const mp::MapIndex index(map);
  if (o.question == "info") {
    std::cout << (o.json ? "" : o.map + "\n") << mp::report_info(index, o.json);
  } else if (o.question == "contains") {
    std::cout << mp::report_contains(index, from, o.json);
  } else if (o.question == "connected") {
    std::cout << mp::report_connected(index, i, j, o.json);
  } else if (o.question == "polytope") {
    if (polytope >= map.polytopes.size()) {
      const std::size_t n = map.polytopes.size();
      throw std::invalid_argument("'polytope': ID is " + std::to_string(polytope) + ", but " + o.map +
                                  " has " + std::to_string(n) + " polytopes" +
                                  (n > 0 ? " (ids 0.." + std::to_string(n - 1) + ")" : std::string()));
    }
    std::cout << (o.json ? mp::polytope_document(map, polytope, poses)
                         : mp::polytope_text(map, polytope, poses));
  } else if (o.question == "corridor") {
    std::cout << mp::report_corridor(index, from, to, o.json);
  } else {
    std::cout << mp::report_path(index, from, to, o.json);
  }
  return 0;
}

const bool registered = topomap::tools::register_command(
    {"query",
     "ask a map file: info, contains X Y Z, connected I J, path X1 Y1 Z1 X2 Y2 Z2, corridor X1 Y1 Z1 X2 Y2 "
     "Z2, "
     "polytope ID",
     60, [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       sub.add_option("map", opt->map, "map file written by topomap build")->required();
       sub.add_option("question", opt->question, "info | contains | connected | path | corridor | polytope")
           ->required();
       sub.add_option("arguments", opt->arguments,
                      "coordinates (metres, world frame) or polytope ids, as the question needs (default: "
                      "none, as info needs)");
       sub.add_flag("--json", opt->json, "one JSON object instead of text (docs/formats.md)");
       sub.add_option("--poses", opt->poses,
                      "poses placing 'polytope ID': optimised (default, also optimized) or odometry");
       // Extras are refused by run(), which can say that "-inf" is not a finite coordinate.
       sub.allow_extras(true);
       // Coordinates may be negative: stop treating "-1.5" as an option once the question is given.
       sub.positionals_at_end(false);
       CLI::App* parsed = &sub;  // owned by the program's CLI::App, which outlives the action
       return std::function<int()>([opt, parsed] {
         opt->extras = parsed->remaining();
         return run(*opt);
       });
     }});

}  // namespace
