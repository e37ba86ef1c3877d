// `topomap polytope --cloud FILE [--query X Y Z] [--box ...] [--margin M] [--mode paper|large] [--relax]
// [--repeat N]
// [--json] [--ply OUT]`: the largest point-free convex polytope around a query point in one cloud. A cloud
// that observed too little around the query (polytope::why_unobserved) is an error, never a box-sized
// "free" polytope from no data.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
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
#include "polytope/observation.hpp"
#include "polytope/polytope.hpp"
#include "tools/command_registry.hpp"
#include "tools/option_checks.hpp"
#include "tools/stage_json.hpp"

namespace {

namespace poly = topomap::polytope;

struct Options {
  std::string cloud;
  std::vector<double> query{0.0, 0.0, 0.0};
  std::vector<double> box{-10.0, -10.0, -10.0, 10.0, 10.0, 10.0};
  double margin = 0.0;
  double min_range = 0.0;
  double radius_factor = poly::Options{}.radius_factor;
  int box_samples = poly::Options{}.box_face_samples;
  int star_cells = poly::Options{}.star_cells;
  std::string mode = "paper";
  bool relax = poly::Options{}.relax;
  bool turn = poly::Options{}.turn;
  bool split = poly::Options{}.split;
  std::string hull = "quickhull";
  int repeat = 1;
  std::size_t min_points = poly::ObservationRule{}.min_points;
  double min_coverage = poly::ObservationRule{}.min_azimuth_coverage;
  bool json = false;
  std::string ply;
};

/// Input points strictly inside (every plane has a.p < b - 1e-9): the guarantee says none.
std::size_t points_inside(const poly::Polytope& p, const std::vector<Eigen::Vector3d>& points) {
  return p.count_strictly_inside(points, 1e-9);  // one test per point outside, not one per plane
}

/// ASCII PLY of the polytope's faces (polygons), input frame, for viewing. Written atomically: a failure
/// leaves a previous file unchanged.
void write_ply(const std::string& path, const poly::Polytope& p) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  std::size_t faces = 0;
  for (const auto& f : p.faces) faces += f.size() >= 3 ? 1 : 0;
  out << "ply\nformat ascii 1.0\ncomment topomap polytope, volume " << p.volume() << " m^3\nelement vertex "
      << p.vertices.size() << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
      << faces << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.precision(17);
  for (const auto& v : p.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& f : p.faces) {
    if (f.size() < 3) continue;
    out << f.size();
    for (int v : f) out << ' ' << v;
    out << '\n';
  }
  topomap::io::write_file_atomically(path, out.str());
}

poly::Options polytope_options(const Options& o) {
  poly::Options options;
  options.box.min = Eigen::Vector3d(o.box[0], o.box[1], o.box[2]);
  options.box.max = Eigen::Vector3d(o.box[3], o.box[4], o.box[5]);
  options.margin = o.margin;
  options.radius_factor = o.radius_factor;
  options.box_face_samples = o.box_samples;
  options.star_cells = o.star_cells;
  options.relax = o.relax;
  options.turn = o.turn;
  options.split = o.split;
  options.mode = topomap::tools::parse_named("--mode", [&] { return poly::mode_from_string(o.mode); });
  options.hull = topomap::tools::parse_named("--hull", [&] { return poly::hull_from_string(o.hull); });
  return options;
}

nlohmann::json xyz(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

/// The polytope in the keys of the planner schema's polytope object (docs/formats.md, "JSON for
/// planners"), in the cloud's frame: {x : normals_k . x <= offsets_k}, faces[k] on row k.
nlohmann::json geometry(const poly::Polytope& p) {
  nlohmann::json normals = nlohmann::json::array(), offsets = nlohmann::json::array();
  for (Eigen::Index k = 0; k < p.A.rows(); ++k) {
    normals.push_back(xyz(p.A.row(k).transpose()));
    offsets.push_back(p.b(k));
  }
  nlohmann::json vertices = nlohmann::json::array();
  for (const Eigen::Vector3d& v : p.vertices) vertices.push_back(xyz(v));
  return {{"halfspaces", {{"normals", normals}, {"offsets", offsets}}},
          {"vertices", vertices},
          {"faces", p.faces},
          {"interior", xyz(p.interior_point)},
          {"depth_m", p.interior_depth},
          {"volume_m3", p.volume()}};
}

nlohmann::json report(const Options& o, const poly::Polytope& p, const std::vector<Eigen::Vector3d>& points,
                      std::size_t near_dropped, std::size_t read_nonfinite, double median_ms,
                      const nlohmann::json& stage_ms) {
  const Eigen::Vector3d q(o.query[0], o.query[1], o.query[2]);
  const double query_slack = (p.b - p.A * q).minCoeff();
  return {{"cloud", o.cloud},
          {"mode", o.mode},
          {"points", points.size()},
          {"points_dropped_near_query", near_dropped},
          {"points_outside_box", p.counts.outside_box},
          {"dropped_nonfinite", read_nonfinite + p.counts.dropped_nonfinite},
          {"volume", p.volume()},
          {"planes", p.plane_count()},
          {"vertices", p.vertices.size()},
          {"star_vertices", p.counts.star_vertices},
          {"star_cells", p.counts.star_cells},
          {"radius_factor", o.radius_factor},
          {"points_inside", points_inside(p, points)},
          {"query_inside", query_slack >= o.margin && query_slack > 0.0},
          {"query_depth", query_slack},
          {"interior_point", {p.interior_point.x(), p.interior_point.y(), p.interior_point.z()}},
          {"interior_depth", p.interior_depth},
          {"radius", p.radius},
          {"repaired_violations", p.counts.repaired_violations},
          {"repair_planes", p.counts.repair_planes},
          {"relaxed_planes", p.counts.relaxed_planes},
          {"turned_planes", p.counts.turned_planes},
          {"split_planes", p.counts.split_planes},
          {"relax_rounds", p.counts.relax_rounds},
          {"relax", o.relax},
          {"turn", o.turn},
          {"split", o.split},
          {"qhull_hulls", p.counts.qhull_hulls},
          {"polytope", geometry(p)},
          {"repeat", o.repeat},
          {"median_ms", median_ms},
          {"stage_ms", stage_ms}};
}

/// Refuses a cloud that observed too little around the query: its polytope would be the box, unmeasured.
void require_observed(const Options& o, const std::vector<Eigen::Vector3d>& points,
                      const Eigen::Vector3d& query, std::size_t read_nonfinite) {
  poly::ObservationRule rule;
  rule.min_points = o.min_points;
  rule.min_azimuth_coverage = o.min_coverage;
  const poly::Observation seen = poly::observe(points, query, rule.near_range_m);
  const std::string why = poly::why_unobserved(seen, rule);
  if (why.empty()) return;
  std::ostringstream msg;
  msg << o.cloud << ": too little observed around the query (" << query.x() << ", " << query.y() << ", "
      << query.z() << "): " << why << "; the file gave " << points.size() << " finite points"
      << (read_nonfinite ? " (" + std::to_string(read_nonfinite) + " non-finite dropped)" : std::string())
      << "; no polytope from unmeasured space (see --min-points, --min-coverage)";
  throw std::runtime_error(msg.str());
}

int run(const Options& o) {
  if (!o.ply.empty()) topomap::io::require_distinct_paths({{"--cloud", o.cloud}}, {{"--ply", o.ply}});
  const poly::Options options = polytope_options(o);
  poly::validate_options(options);  // before reading the cloud
  topomap::io::PointCloud cloud = topomap::io::read_cloud(o.cloud);
  const Eigen::Vector3d query(o.query[0], o.query[1], o.query[2]);
  std::vector<Eigen::Vector3d> points;
  std::size_t near_dropped = 0;
  for (const auto& p : cloud.points) {
    if (o.min_range > 0.0 && (p - query).norm() < o.min_range) {
      ++near_dropped;
      continue;
    }
    points.push_back(p);
  }
  require_observed(o, points, query, cloud.dropped_nonfinite);
  std::vector<double> ms;
  std::vector<poly::Timings> stages;
  poly::Polytope result;
  for (int r = 0; r < o.repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    result = poly::generate(points, query, options);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    stages.push_back(result.timings);
  }
  std::sort(ms.begin(), ms.end());
  const nlohmann::json r = report(o, result, points, near_dropped, cloud.dropped_nonfinite, ms[ms.size() / 2],
                                  topomap::tools::median_stage_ms(stages));
  if (!o.ply.empty()) write_ply(o.ply, result);
  if (o.json) {
    std::cout << r.dump() << "\n";
  } else {
    std::cout << o.cloud << ": " << r["points"] << " points (" << r["points_outside_box"]
              << " outside the box, " << r["dropped_nonfinite"] << " non-finite)\n"
              << "volume " << result.volume() << " m^3, " << r["planes"] << " planes, " << r["vertices"]
              << " vertices\npoints inside " << r["points_inside"] << ", query inside "
              << (r["query_inside"].get<bool>() ? "yes" : "no") << " (depth "
              << r["query_depth"].get<double>() << " m), repaired " << r["repaired_violations"] << "\nmedian "
              << r["median_ms"].get<double>() << " ms over " << o.repeat << " run(s)\n";
  }
  return r["points_inside"].get<std::size_t>() == 0 ? 0 : 3;
}

const bool registered = topomap::tools::register_command(
    {"polytope", "largest point-free convex polytope around a query point in one cloud", 40,
     [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       sub.add_option("--cloud", opt->cloud, "point cloud: .xyz, KITTI .bin, .pcd or .ply")->required();
       namespace lim = poly::limits;
       using topomap::tools::finite_in;
       sub.add_option("--query", opt->query, "query point X Y Z, cloud frame (m)")
           ->expected(3)
           ->check(finite_in(-lim::max_coordinate_m, lim::max_coordinate_m, "m"));
       sub.add_option("--box", opt->box,
                      "bounding box XMIN YMIN ZMIN XMAX YMAX ZMAX (m), each min below its max")
           ->expected(6)
           ->check(finite_in(-lim::max_coordinate_m, lim::max_coordinate_m, "m"));
       sub.add_option("--margin", opt->margin, "every plane at least this far from the query (m)")
           ->check(finite_in(0.0, lim::max_margin_m, "m"));
       sub.add_option("--min-range", opt->min_range, "drop points closer than this to the query first (m)")
           ->check(finite_in(0.0, lim::max_coordinate_m, "m"));
       sub.add_option("--radius-factor", opt->radius_factor,
                      "flip radius R over the largest distance; above 0.5 (0.5 itself is refused)")
           ->check(finite_in(0.5, lim::max_radius_factor));
       sub.add_option("--box-samples", opt->box_samples, "virtual points per box edge between corners")
           ->check(finite_in(0, lim::max_box_face_samples));
       sub.add_option(
              "--star-cells", opt->star_cells,
              "star polytope from the nearest point per direction cell, this many cells per cube "
              "face edge (every point still verified; 0: by mode, paper 32 from 4,096 points in the box "
              "when the cells keep at most half, large 32 above 32,768; --json's star_cells says)")
           ->check(finite_in(0, lim::max_star_cells));
       sub.add_option("--mode", opt->mode, "paper or large");
       sub.add_flag(
           "--relax,!--no-relax", opt->relax,
           "move each plane back out to the nearest point no other plane keeps out (the default; "
           "larger polytopes, every point still verified); --no-relax: the paper's planes as they are");
       sub.add_flag("--turn,!--no-turn", opt->turn,
                    "with the relaxation, turn each plane to face the points it alone keeps out when that "
                    "grows the polytope (the default); --no-turn: move planes only");
       sub.add_flag(
           "--split,!--no-split", opt->split,
           "with the relaxation, replace each plane by planes tangent to the polytope's inertia "
           "ellipsoid that keep out the points it alone keeps out, when that grows the polytope (the "
           "default); --no-split: keep each plane one plane");
       sub.add_option("--hull", opt->hull, "hull of the flipped points: quickhull or qhull");
       sub.add_option("--repeat", opt->repeat, "runs; the median time is reported")
           ->check(finite_in(1, 1000));
       sub.add_option("--min-points", opt->min_points,
                      "fewest finite points farther than 0.05 m from the query for the cloud to count as "
                      "observed (else an error)")
           ->check(finite_in(0, 1e9));
       sub.add_option("--min-coverage", opt->min_coverage,
                      "least fraction of the 36 10-degree azimuth sectors around the query holding a point")
           ->check(finite_in(0.0, 1.0));
       sub.add_flag("--json", opt->json, "print one JSON object");
       sub.add_option("--ply", opt->ply,
                      "write the polytope as .ply (atomically; not the --cloud file; default: not written)");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
