// `topomap polytope --cloud FILE [--query X Y Z] [--box ...] [--margin M] [--mode paper|large] [--repeat N]
// [--json] [--ply OUT]`: the largest point-free convex polytope around a query point in one cloud.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/cloud_file.hpp"
#include "polytope/polytope.hpp"
#include "tools/command_registry.hpp"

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
  std::string mode = "paper";
  std::string hull = "quickhull";
  int repeat = 1;
  bool json = false;
  std::string ply;
};

/// Input points strictly inside (every plane has a.p < b - 1e-9): the guarantee says none.
std::size_t points_inside(const poly::Polytope& p, const std::vector<Eigen::Vector3d>& points) {
  std::size_t inside = 0;
  for (const auto& x : points)
    if (x.allFinite() && ((p.A * x - p.b).array() < -1e-9).all()) ++inside;
  return inside;
}

/// ASCII PLY of the polytope's faces (polygons), input frame, for viewing.
void write_ply(const std::string& path, const poly::Polytope& p) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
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
  if (!out) throw std::runtime_error("error while writing " + path);
}

poly::Options polytope_options(const Options& o) {
  poly::Options options;
  options.box.min = Eigen::Vector3d(o.box[0], o.box[1], o.box[2]);
  options.box.max = Eigen::Vector3d(o.box[3], o.box[4], o.box[5]);
  options.margin = o.margin;
  options.radius_factor = o.radius_factor;
  options.box_face_samples = o.box_samples;
  if (o.mode != "paper" && o.mode != "large") throw std::invalid_argument("--mode must be paper or large");
  options.mode = o.mode == "large" ? poly::Mode::large : poly::Mode::paper;
  if (o.hull != "quickhull" && o.hull != "qhull")
    throw std::invalid_argument("--hull must be quickhull or qhull");
  options.hull = o.hull == "qhull" ? poly::HullBackend::qhull : poly::HullBackend::quickhull;
  return options;
}

nlohmann::json report(const Options& o, const poly::Polytope& p, const std::vector<Eigen::Vector3d>& points,
                      std::size_t near_dropped, double median_ms) {
  const Eigen::Vector3d q(o.query[0], o.query[1], o.query[2]);
  const double query_slack = (p.b - p.A * q).minCoeff();
  const auto& t = p.timings;
  return {{"cloud", o.cloud},
          {"mode", o.mode},
          {"points", points.size()},
          {"points_dropped_near_query", near_dropped},
          {"points_outside_box", p.counts.outside_box},
          {"dropped_nonfinite", p.counts.dropped_nonfinite},
          {"volume", p.volume()},
          {"planes", p.plane_count()},
          {"vertices", p.vertices.size()},
          {"star_vertices", p.counts.star_vertices},
          {"points_inside", points_inside(p, points)},
          {"query_inside", query_slack >= o.margin && query_slack > 0.0},
          {"query_depth", query_slack},
          {"interior_point", {p.interior_point.x(), p.interior_point.y(), p.interior_point.z()}},
          {"interior_depth", p.interior_depth},
          {"radius", p.radius},
          {"repaired_violations", p.counts.repaired_violations},
          {"repair_planes", p.counts.repair_planes},
          {"qhull_hulls", p.counts.qhull_hulls},
          {"repeat", o.repeat},
          {"median_ms", median_ms},
          {"stage_ms",
           {{"crop", t.crop_ms},
            {"flip", t.flip_ms},
            {"hull", t.hull_ms},
            {"convexify", t.convexify_ms},
            {"verify_repair", t.verify_ms},
            {"finish", t.redundancy_ms},
            {"total", t.total_ms}}}};
}

int run(const Options& o) {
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
  const poly::Options options = polytope_options(o);
  if (o.repeat < 1) throw std::invalid_argument("--repeat must be at least 1");
  std::vector<double> ms;
  poly::Polytope result;
  for (int r = 0; r < o.repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    result = poly::generate(points, query, options);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  const nlohmann::json r = report(o, result, points, near_dropped, ms[ms.size() / 2]);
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
       sub.add_option("--query", opt->query, "query point X Y Z, cloud frame (m)")->expected(3);
       sub.add_option("--box", opt->box, "bounding box XMIN YMIN ZMIN XMAX YMAX ZMAX (m)")->expected(6);
       sub.add_option("--margin", opt->margin, "every plane at least this far from the query (m)");
       sub.add_option("--min-range", opt->min_range, "drop points closer than this to the query first (m)");
       sub.add_option("--radius-factor", opt->radius_factor, "flip radius R over the largest distance");
       sub.add_option("--box-samples", opt->box_samples, "virtual points per box edge between corners");
       sub.add_option("--mode", opt->mode, "paper or large");
       sub.add_option("--hull", opt->hull, "hull of the flipped points: quickhull or qhull");
       sub.add_option("--repeat", opt->repeat, "runs; the median time is reported");
       sub.add_flag("--json", opt->json, "print one JSON object");
       sub.add_option("--ply", opt->ply, "write the polytope as .ply");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
