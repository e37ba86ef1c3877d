// `topomap corridor --cloud F --path P.txt [--box-half X Y Z] [--margin M] [--mode paper|large]
// [--out corridor.json] [--ply F] [--repeat N] [--json]`: a safe flight corridor (paper Sec. V.B) of
// overlapping point-free convex polytopes along a leading path in one cloud (polytope/corridor.hpp).
// A waypoint the corridor cannot be made at is an error naming the path file's line, the waypoint and why;
// nothing is written then.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <locale>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/cloud_file.hpp"
#include "io/error.hpp"
#include "io/text_parsing.hpp"
#include "mapping/query/map_query_corridor.hpp"
#include "polytope/corridor.hpp"
#include "tools/command_registry.hpp"
#include "tools/option_checks.hpp"
#include "tools/stage_json.hpp"

namespace {

namespace poly = topomap::polytope;
namespace mp = topomap::mapping;

struct Options {
  std::string cloud, path, mode = "paper", out, ply;
  std::vector<double> box_half{2.0, 2.0, 1.0};
  double margin = 0.0;
  double min_overlap = poly::CorridorOptions{}.min_overlap_depth;
  int star_cells = poly::CorridorOptions{}.star_cells;
  int repeat = 1;
  bool json = false;
};

/// The leading path: one "x y z" a line ('#' comments and blank lines skipped); `lines[k]` is the line of
/// waypoint k. Throws io::IoError naming the file and the line.
std::vector<Eigen::Vector3d> read_path(const std::string& file, std::vector<std::size_t>& lines) {
  namespace d = topomap::io::detail;
  std::vector<Eigen::Vector3d> path;
  d::for_each_number_line(file, [&](std::size_t line, const std::vector<double>& numbers) {
    d::require_finite_count(file, line, numbers, 3, "waypoint (x y z)");
    if (path.size() == poly::corridor_limits::max_path_points)
      throw topomap::io::IoError(file, line, "more than " + std::to_string(path.size()) + " waypoints");
    path.emplace_back(numbers[0], numbers[1], numbers[2]);
    lines.push_back(line);
  });
  return path;
}

mp::CorridorPolytope view(const poly::Corridor& c, std::size_t k) {
  const poly::CorridorPiece& piece = c.pieces[k];
  const poly::Polytope& p = piece.polytope;
  mp::CorridorPolytope v;
  v.A = p.A;
  v.b = p.b;
  v.vertices = p.vertices;
  v.faces = p.faces;
  v.seed = piece.seed;
  v.interior = p.interior_point;
  v.depth_m = p.interior_depth;
  v.volume_m3 = p.volume();
  if (k + 1 < c.pieces.size()) v.overlap_with_next = std::make_pair(piece.overlap_point, piece.overlap_depth);
  return v;
}

nlohmann::json corridor_document(const Options& o, const poly::Corridor& c) {
  nlohmann::json polytopes = nlohmann::json::array();
  for (std::size_t k = 0; k < c.pieces.size(); ++k) {
    nlohmann::json p = mp::corridor_polytope_json(view(c, k));
    p["seed_arc_m"] = c.pieces[k].seed_arc_m;
    polytopes.push_back(std::move(p));
  }
  return {{"schema", mp::kCorridorSchemaName},
          {"schema_version", mp::kCorridorSchemaVersion},
          {"document", "corridor"},
          {"cloud", o.cloud},
          {"path", o.path},
          {"mode", o.mode},
          {"star_cells", o.star_cells},
          {"margin_m", o.margin},
          {"box_half_m", o.box_half},
          {"path_covered", c.path_covered},
          {"min_overlap_depth_m", c.min_overlap_depth},
          {"polytopes", polytopes}};
}

/// ASCII PLY of every polytope's faces (one vertex list, polygons), for viewing; written atomically.
std::string ply_text(const poly::Corridor& c) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  std::size_t vertices = 0, faces = 0;
  for (const auto& piece : c.pieces) {
    vertices += piece.polytope.vertices.size();
    for (const auto& f : piece.polytope.faces) faces += f.size() >= 3 ? 1 : 0;
  }
  out << "ply\nformat ascii 1.0\ncomment topomap corridor, " << c.pieces.size()
      << " polytopes\nelement vertex " << vertices
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << faces
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.precision(17);
  for (const auto& piece : c.pieces)
    for (const auto& v : piece.polytope.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  std::size_t first = 0;
  for (const auto& piece : c.pieces) {
    for (const auto& f : piece.polytope.faces) {
      if (f.size() < 3) continue;
      out << f.size();
      for (int v : f) out << ' ' << first + static_cast<std::size_t>(v);
      out << '\n';
    }
    first += piece.polytope.vertices.size();
  }
  return out.str();
}

int run(const Options& o) {
  std::vector<topomap::io::NamedPath> outputs;
  if (!o.out.empty()) outputs.push_back({"--out", o.out});
  if (!o.ply.empty()) outputs.push_back({"--ply", o.ply});
  topomap::io::require_distinct_paths({{"--cloud", o.cloud}, {"--path", o.path}}, outputs);
  poly::CorridorOptions options;
  options.box_half = Eigen::Vector3d(o.box_half[0], o.box_half[1], o.box_half[2]);
  options.margin = o.margin;
  options.min_overlap_depth = o.min_overlap;
  options.star_cells = o.star_cells;
  options.mode = topomap::tools::parse_named("--mode", [&] { return poly::mode_from_string(o.mode); });
  std::vector<std::size_t> lines;
  const std::vector<Eigen::Vector3d> path = read_path(o.path, lines);
  const topomap::io::PointCloud cloud = topomap::io::read_cloud(o.cloud);
  std::vector<double> ms;
  poly::Corridor c;
  for (int r = 0; r < o.repeat; ++r) {
    try {
      c = poly::corridor(cloud.points, path, options);
    } catch (const poly::CorridorError& e) {
      if (e.waypoint() < lines.size()) throw topomap::io::IoError(o.path, lines[e.waypoint()], e.what());
      throw std::invalid_argument(o.path + ": " + e.what());
    }
    ms.push_back(c.timings.total_ms);
  }
  std::sort(ms.begin(), ms.end());
  const std::size_t inside = poly::points_strictly_inside(c, cloud.points);
  // Both files are made in memory first, then written: a failure leaves the previous files unchanged.
  const std::string document = o.out.empty() ? "" : corridor_document(o, c).dump() + "\n";
  const std::string ply = o.ply.empty() ? "" : ply_text(c);
  if (!o.out.empty()) topomap::io::write_file_atomically(o.out, document);
  if (!o.ply.empty()) topomap::io::write_file_atomically(o.ply, ply);
  const auto& t = c.timings;
  const nlohmann::json r = {{"polytopes", c.pieces.size()},
                            {"planes", c.planes},
                            {"median_ms", ms[ms.size() / 2]},
                            {"path_covered", c.path_covered},
                            {"min_overlap_depth_m", c.min_overlap_depth},
                            {"points_inside", inside},
                            {"volume_m3", c.volume_m3},
                            {"cloud", o.cloud},
                            {"path", o.path},
                            {"mode", o.mode},
                            {"star_cells", o.star_cells},
                            {"margin_m", o.margin},
                            {"box_half_m", o.box_half},
                            {"waypoints", path.size()},
                            {"cloud_points", c.cloud_points},
                            {"repairs", c.repairs},
                            {"generated", t.generated},
                            {"repeat", o.repeat},
                            {"stage_ms",
                             {{"index", t.index_ms},
                              {"crop", t.crop_ms},
                              {"generate", t.generate_ms},
                              {"generate_stages", topomap::tools::polytope_stage_ms(t.stages)},
                              {"shrink", t.shrink_ms},
                              {"overlap", t.overlap_ms},
                              {"check", t.check_ms},
                              {"total", t.total_ms}}}};
  if (o.json) {
    std::cout << r.dump() << "\n";
  } else {
    std::cout << o.path << ": " << path.size() << " waypoints in " << o.cloud << " (" << c.cloud_points
              << " points)\n"
              << c.pieces.size() << " polytopes, " << c.planes << " planes, " << c.volume_m3
              << " m^3; path covered " << (c.path_covered ? "yes" : "no") << ", min overlap depth "
              << c.min_overlap_depth << " m, points inside " << inside << "\nmedian " << ms[ms.size() / 2]
              << " ms over " << o.repeat << " run(s)\n";
  }
  return inside == 0 && c.path_covered ? 0 : 3;
}

const bool registered = topomap::tools::register_command(
    {"corridor",
     "overlapping point-free convex polytopes along a leading path in one cloud (flight corridor)", 45,
     [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       namespace lim = poly::corridor_limits;
       using topomap::tools::finite_in;
       sub.add_option("--cloud", opt->cloud, "point cloud: .xyz, KITTI .bin, .pcd or .ply")->required();
       sub.add_option("--path", opt->path, "leading path: one \"x y z\" waypoint a line (cloud frame, m)")
           ->required();
       sub.add_option("--box-half", opt->box_half,
                      "half extents X Y Z of the box around each seed whose points make its polytope (m)")
           ->expected(3)
           ->check(finite_in(lim::min_box_half_m, lim::max_box_half_m, "m"));
       sub.add_option("--margin", opt->margin,
                      "robot radius: polytopes shrunk so a ball of it centred inside is collision free (m)")
           ->check(finite_in(0.0, lim::max_margin_m, "m"));
       sub.add_option("--min-overlap", opt->min_overlap,
                      "consecutive polytopes overlap at least this deep when possible (m)")
           ->check(finite_in(1e-9, lim::max_min_overlap_m, "m"));
       sub.add_option("--mode", opt->mode, "paper or large");
       sub.add_option("--star-cells", opt->star_cells,
                      "each polytope's star from the nearest point per direction cell, this many cells per "
                      "cube face edge (0: every point; every point is verified either way)")
           ->check(finite_in(0, poly::limits::max_star_cells));
       sub.add_option("--out", opt->out,
                      "write the corridor as JSON (docs/formats.md, atomically; default: not written)");
       sub.add_option("--ply", opt->ply,
                      "write every polytope's faces as .ply (atomically; default: not written)");
       sub.add_option("--repeat", opt->repeat, "runs; the median time is reported")
           ->check(finite_in(1, 1000));
       sub.add_flag("--json", opt->json, "print one JSON object");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
