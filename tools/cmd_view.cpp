// `topomap view MAP [--out FILE.html] [--poses optimised|odometry|both] [--path X1 Y1 Z1 X2 Y2 Z2]
// [--points N] [--metrics FILE]`: one self-contained HTML file (three.js, the viewer and the map's data
// inlined: it opens from disk, without a server or network) that shows the map in 3D (docs/formats.md,
// "The viewer"). The page is made in memory and written atomically (io::write_file_atomically).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "mapping/export/map_export_loops.hpp"
#include "mapping/export/map_export_svg_writer.hpp"
#include "mapping/export/map_view_data.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "tools/command_registry.hpp"
#include "tools/option_checks.hpp"

namespace topomap::tools {
// Generated at build time from viewer/src/ and viewer/node_modules (viewer/embed_assets.cmake).
std::string_view viewer_template();
std::string_view viewer_script();
std::string_view viewer_style();
}  // namespace topomap::tools

namespace {

namespace fs = std::filesystem;
namespace mp = topomap::mapping;

struct Options {
  std::string map, out, metrics;
  std::string poses = "both";
  std::vector<double> path;
  std::size_t points = 0;
};

/// Replaces the one `marker` of the template by `text`.
void fill(std::string& page, const std::string& marker, std::string_view text) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos || page.find(marker, at + 1) != std::string::npos)
    throw std::logic_error("viewer template: " + marker +
                           " must occur exactly once (viewer/src/viewer.html)");
  page.replace(at, marker.size(), text);
}

/// The JSON inside a <script> element: every '<' (they occur only inside strings, such as a path) as
/// \u003c, so that no "</script" or "<!--" in a file name can end or change the element.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

int run(const Options& o) {
  const std::string out = o.out.empty() ? fs::path(o.map).replace_extension(".html").string() : o.out;
  std::vector<topomap::io::NamedPath> inputs = {{"map", o.map}};
  inputs.push_back(o.metrics.empty()
                       ? topomap::io::NamedPath{"metrics.json beside the map",
                                                (fs::path(o.map).parent_path() / "metrics.json").string()}
                       : topomap::io::NamedPath{"--metrics", o.metrics});
  topomap::io::require_distinct_paths(inputs, {{"--out", out}});
  topomap::io::require_regular_file(o.map, "map");
  const mp::TopoMap map = mp::load_map(o.map);

  mp::ViewRequest request;
  request.map_file = fs::path(o.map).filename().string();
  request.poses = o.poses == "optimized" ? "optimised" : o.poses;
  request.max_points = o.points;
  if (!o.path.empty()) {
    request.path = std::make_pair(Eigen::Vector3d(o.path[0], o.path[1], o.path[2]),
                                  Eigen::Vector3d(o.path[3], o.path[4], o.path[5]));
  }
  // The build's loop closures: metrics.json (given, or the one beside the map), as export reads them.
  mp::LoopRecords loops = mp::read_loop_records(o.map, o.metrics, map);
  if (!loops.warning.empty()) std::cerr << "view: " << loops.warning << "\n";
  request.loops = std::move(loops.loops);
  request.loops_source = std::move(loops.source);
  mp::ViewStats stats;
  const std::string data = mp::view_data_json(map, request, stats);

  std::string page(topomap::tools::viewer_template());
  fill(page, "<!--TOPOMAP_TITLE-->", mp::svg::escaped(request.map_file));
  fill(page, "/*TOPOMAP_STYLE*/", topomap::tools::viewer_style());
  fill(page, "/*TOPOMAP_DATA*/", script_safe(data));
  fill(page, "/*TOPOMAP_SCRIPT*/", topomap::tools::viewer_script());
  topomap::io::write_file_atomically(out, page);

  std::cout << "view " << out << ": " << stats.polytopes << " polytopes, " << map.keyframes.size()
            << " keyframes, " << map.edges.size() << " edges, ";
  if (request.loops) {
    std::cout << request.loops->size() << " loop closures (" << request.loops_source << ")";
  } else {
    std::cout << request.loops_source;
  }
  if (o.points > 0) std::cout << ", " << stats.points << " keyframe points";
  std::cout << " (" << page.size() / 1024 << " KiB)\n";
  if (stats.odometry_rigid > 0) {
    std::cout << "  " << stats.odometry_rigid << " polytopes change shape under the odometry poses: "
              << "the slider moves them rigidly with their anchor keyframe\n";
  }
  if (request.path) std::cout << "  path: " << stats.path_text << "\n";
  std::cout << "  open it in a browser (no server needed): file://" << fs::absolute(out).string() << "\n";
  return 0;
}

const bool registered = topomap::tools::register_command(
    {"view", "write a self-contained HTML page showing the map in 3D (open it from disk in a browser)", 75,
     [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       sub.add_option("map", opt->map, "map file written by topomap build")->required();
       sub.add_option("--out", opt->out, "the HTML file (default: MAP with the extension .html)");
       sub.add_option("--poses", opt->poses,
                      "poses shown first: both (default; slider at optimised, odometry trajectory shown), "
                      "optimised (also optimized) or odometry")
           ->check(CLI::IsMember({"both", "optimised", "optimized", "odometry"}));
       sub.add_option("--path", opt->path,
                      "a path query from X1 Y1 Z1 to X2 Y2 Z2 (world frame, m): its waypoints and polytopes "
                      "(default: none)")
           ->expected(6)
           ->check(topomap::tools::finite_in(-1e7, 1e7, "m"));
       sub.add_option("--points", opt->points,
                      "at most N keyframe points, evenly decimated (default 0: none; points the map stores)")
           ->check(CLI::Range(std::size_t{0}, std::size_t{5000000}));
       sub.add_option("--metrics", opt->metrics,
                      "metrics.json with the build's loop closures (default: the one beside the map)");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
