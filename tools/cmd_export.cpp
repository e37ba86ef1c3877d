// `topomap export MAP [--ply FILE] [--svg FILE] [--png FILE] [--poses optimised|odometry]`: views of a
// map file. The PNG is the SVG rendered by rsvg-convert (librsvg2-bin), which must be installed.
#include <spawn.h>
#include <sys/wait.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "mapping/map_export.hpp"
#include "mapping/map_file.hpp"
#include "tools/command_registry.hpp"

extern char** environ;

namespace {

namespace mp = topomap::mapping;

struct Options {
  std::string map, ply, svg, png;
  std::string poses = "optimised";
};

void report(const char* what, const std::string& path, const mp::ExportStats& stats) {
  std::cout << what << " " << path << ": " << stats.polytopes_drawn << " polytopes drawn";
  if (stats.side_by_side) std::cout << " (before and after deformation side by side)";
  std::cout << "\n";
  if (stats.polytopes_skipped > 0) {
    std::cout << "  skipped " << stats.polytopes_skipped << " that could not be rebuilt:\n";
    for (const std::string& why : stats.skipped) std::cout << "    " << why << "\n";
  }
}

/// Runs rsvg-convert SVG -> PNG without a shell (paths are passed as arguments, never interpreted).
void render_png(const std::string& svg, const std::string& png) {
  std::string program = "rsvg-convert", flag = "-o";
  std::string out = png, in = svg;
  char* argv[] = {program.data(), flag.data(), out.data(), in.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, argv, environ) != 0) {
    throw std::runtime_error(
        "--png needs rsvg-convert (Debian package librsvg2-bin), which could not be started");
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("rsvg-convert failed to render " + svg + " into " + png);
  }
}

int run(const Options& o) {
  if (o.ply.empty() && o.svg.empty() && o.png.empty())
    throw std::invalid_argument("give --ply, --svg or --png");
  if (o.poses != "optimised" && o.poses != "odometry")
    throw std::invalid_argument("--poses is optimised or odometry");
  const mp::TopoMap map = mp::load_map(o.map);
  if (!o.ply.empty()) {
    report("PLY", o.ply,
           mp::write_ply(map, o.ply, o.poses == "odometry" ? mp::PoseSet::odometry : mp::PoseSet::optimised));
  }
  const std::string svg = !o.svg.empty() ? o.svg : o.png + ".svg";
  if (!o.svg.empty() || !o.png.empty()) report("SVG", svg, mp::write_svg(map, svg));
  if (!o.png.empty()) {
    render_png(svg, o.png);
    std::cout << "PNG " << o.png << "\n";
  }
  return 0;
}

const bool registered = topomap::tools::register_command(
    {"export", "write views of a map: --ply mesh (MeshLab/CloudCompare), --svg / --png top view", 70,
     [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       sub.add_option("map", opt->map, "map file written by topomap build")
           ->required()
           ->check(CLI::ExistingFile);
       sub.add_option("--ply", opt->ply, "coloured polytope mesh plus trajectory (ASCII PLY)");
       sub.add_option("--svg", opt->svg, "top view: footprints and trajectory, before/after deformation");
       sub.add_option("--png", opt->png, "the top view rendered to PNG (needs rsvg-convert)");
       sub.add_option("--poses", opt->poses, "poses placing the PLY mesh: optimised (default) or odometry");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
