// `topomap export MAP [--ply FILE] [--svg FILE] [--png FILE] [--json FILE] [--plot-trajectory FILE]
// [--poses optimised|odometry] [--metrics FILE] [--ground-truth FILE]`: views of a map file, and the whole
// map as JSON for planners (docs/formats.md). The PNGs are SVGs rendered by rsvg-convert (librsvg2-bin),
// which must be installed. Every view is made in memory first and then written atomically
// (io::write_file_atomically): a failed render writes nothing, and a failed write leaves the previous file
// byte-identical.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "mapping/export/map_export.hpp"
#include "mapping/export/map_export_loops.hpp"
#include "mapping/export/map_export_png.hpp"
#include "mapping/export/map_export_truth.hpp"
#include "mapping/export/plot_trajectory_error.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/query/map_json.hpp"
#include "tools/command_registry.hpp"

namespace {

namespace fs = std::filesystem;
namespace mp = topomap::mapping;

struct Options {
  std::string map, ply, svg, png, json, plot, metrics, ground_truth;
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

/// What the top view shows besides footprints and trajectories.
void report_top_view(const mp::ExportStats& stats, const mp::TopViewOptions& options) {
  std::cout << "  " << stats.ids_labelled
            << " polytope ids labelled (the others would overlap one or leave the panel), "
            << stats.loop_edges_drawn << " loop-edge lines ("
            << (options.loops
                    ? std::to_string(options.loops->size()) + " loop closures from " + options.loops_source
                    : options.loops_source)
            << "), ground truth "
            << (options.ground_truth ? options.ground_truth->file : "not drawn: " + options.no_ground_truth)
            << "\n";
  if (stats.side_by_side) {
    std::cout << "  overlay: both trajectories";
    if (stats.overlay_zoom > 1.0)
      std::cout << ", zoomed " << stats.overlay_zoom << "x on keyframe " << stats.overlay_keyframe;
    std::cout << "; the largest correction is " << stats.largest_correction_m << " m\n";
  }
}

/// ".png" or ".svg" (any case) at the end of `path`, as lower case; empty otherwise.
std::string picture_kind(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".svg" ? ext : std::string();
}

int run(const Options& o) {
  if (o.ply.empty() && o.svg.empty() && o.png.empty() && o.json.empty() && o.plot.empty()) {
    throw std::invalid_argument(
        "nothing to export: give at least one of --ply FILE, --svg FILE, --png FILE, --json FILE, "
        "--plot-trajectory FILE");
  }
  if (!o.plot.empty() && picture_kind(o.plot).empty())
    throw std::invalid_argument("--plot-trajectory " + o.plot +
                                ": expected a file name ending in .png or .svg");
  const mp::PoseSet poses = mp::parse_pose_set(o.poses, "--poses");
  std::vector<topomap::io::NamedPath> inputs = {{"map", o.map}};
  if (!o.metrics.empty()) inputs.push_back({"--metrics", o.metrics});
  if (!o.ground_truth.empty()) inputs.push_back({"--ground-truth", o.ground_truth});
  const bool top_view = !o.svg.empty() || !o.png.empty();
  // Read without being named: the build's metrics.json beside the map (loop closures), and the poses.txt
  // of the map's sequence (ground truth, checked once the map says where that is).
  if (o.metrics.empty() && (top_view || !o.plot.empty()))
    inputs.push_back(
        {"metrics.json beside the map", (fs::path(o.map).parent_path() / "metrics.json").string()});
  std::vector<topomap::io::NamedPath> outputs;
  if (!o.ply.empty()) outputs.push_back({"--ply", o.ply});
  if (!o.svg.empty()) outputs.push_back({"--svg", o.svg});
  if (!o.png.empty()) outputs.push_back({"--png", o.png});
  if (!o.json.empty()) outputs.push_back({"--json", o.json});
  if (!o.plot.empty()) outputs.push_back({"--plot-trajectory", o.plot});
  topomap::io::require_distinct_paths(inputs, outputs);
  topomap::io::require_regular_file(o.map, "map");
  const mp::TopoMap map = mp::load_map(o.map);
  const std::string map_name = fs::path(o.map).filename().string();
  if (o.ground_truth.empty() && !map.source.empty())
    topomap::io::require_distinct_paths(
        {{"the poses.txt of the map's sequence", (fs::path(map.source) / "poses.txt").string()}}, outputs);

  // The ground truth: --ground-truth, or the poses.txt of the sequence the map was built from.
  std::string no_truth;
  std::optional<mp::GroundTruth> truth;
  if (top_view || !o.plot.empty() || !o.ground_truth.empty())
    truth = mp::find_ground_truth(map, o.ground_truth, "--ground-truth", no_truth);
  if (!o.plot.empty() && !truth) {
    throw std::invalid_argument("--plot-trajectory " + o.plot + ": no ground truth to compare with (" +
                                no_truth + "); give --ground-truth FILE, the KITTI poses of the sequence");
  }
  mp::TopViewOptions view;
  view.map_name = map_name;
  view.ground_truth = truth ? &*truth : nullptr;
  view.no_ground_truth = no_truth;
  if (top_view || !o.plot.empty()) {
    mp::LoopRecords loops = mp::read_loop_records(o.map, o.metrics, map);
    if (!loops.warning.empty()) std::cerr << "export: " << loops.warning << "\n";
    view.loops = std::move(loops.loops);
    view.loops_source = std::move(loops.source);
  }

  // Everything is rendered before the first file is written: a failed PNG render leaves no new PLY or SVG.
  mp::ExportStats ply_stats, svg_stats;
  mp::PlotStats plot_stats;
  const std::string ply = o.ply.empty() ? std::string() : mp::ply_document(map, poses, ply_stats);
  const std::string svg = top_view ? mp::svg_document(map, svg_stats, view) : std::string();
  const std::string png =
      o.png.empty() ? std::string() : mp::png_of_svg(svg, "--png " + o.png, "the top view");
  const std::string json = o.json.empty() ? std::string() : mp::map_document(map);
  std::string plot =
      o.plot.empty()
          ? std::string()
          : mp::trajectory_error_svg(map, *truth, map_name, view.loops ? &*view.loops : nullptr, plot_stats);
  if (picture_kind(o.plot) == ".png")
    plot = mp::png_of_svg(plot, "--plot-trajectory " + o.plot, "the trajectory error plot");
  if (!o.ply.empty()) {
    topomap::io::write_file_atomically(o.ply, ply);
    report("PLY", o.ply, ply_stats);
  }
  if (!o.svg.empty()) {
    topomap::io::write_file_atomically(o.svg, svg);
    report("SVG", o.svg, svg_stats);
  }
  if (!o.png.empty()) {
    topomap::io::write_file_atomically(o.png, png);
    report("PNG", o.png, svg_stats);
  }
  if (top_view) report_top_view(svg_stats, view);
  if (!o.json.empty()) {
    topomap::io::write_file_atomically(o.json, json);
    std::cout << "JSON " << o.json << ": " << map.polytopes.size() << " polytopes, " << map.edges.size()
              << " edges, " << map.keyframes.size() << " keyframes (schema version " << mp::kJsonSchemaVersion
              << ")\n";
  }
  if (!o.plot.empty()) {
    topomap::io::write_file_atomically(o.plot, plot);
    std::cout << "plot " << o.plot << ": position error of " << plot_stats.points
              << " keyframes over the distance travelled, against " << truth->file << " (" << truth->note
              << "): RMSE " << plot_stats.errors.odometry_rmse_m << " m odometry, "
              << plot_stats.errors.optimised_rmse_m << " m optimised\n";
  }
  return 0;
}

const bool registered = topomap::tools::register_command(
    {"export",
     "write views of a map: --ply mesh (MeshLab/CloudCompare), --svg / --png top view, --json for planners",
     70, [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       sub.add_option("map", opt->map, "map file written by topomap build")->required();
       sub.add_option("--ply", opt->ply,
                      "coloured polytope mesh plus trajectory (ASCII PLY; default: not written)");
       sub.add_option("--svg", opt->svg,
                      "top view: footprints and trajectory, before/after deformation (default: not written)");
       sub.add_option(
           "--png", opt->png,
           "the top view rendered to PNG (needs rsvg-convert); no SVG is left (default: not written)");
       sub.add_option(
           "--json", opt->json,
           "the whole map (halfspaces, vertices, edges, poses) as JSON, optimised poses (default: not "
           "written)");
       sub.add_option("--poses", opt->poses,
                      "poses placing the PLY mesh: optimised (default, also optimized) or odometry")
           ->check(CLI::IsMember({"optimised", "optimized", "odometry"}));
       sub.add_option("--plot-trajectory", opt->plot,
                      "FILE.png or FILE.svg: keyframe position error (m) over distance travelled (m) against "
                      "the ground truth, odometry and optimised poses (default: not written)");
       sub.add_option(
           "--ground-truth", opt->ground_truth,
           "KITTI poses of the map's sequence, drawn in the top view and used by --plot-trajectory "
           "(default: the sequence's poses.txt when it is there)");
       sub.add_option("--metrics", opt->metrics,
                      "metrics.json with the build's loop closures for the top view (default: the one beside "
                      "the map)");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
