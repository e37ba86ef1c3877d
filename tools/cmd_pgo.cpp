// `topomap pgo IN.g2o --out OUT.g2o [--json]`: optimises a g2o pose graph and reports g2o's chi2.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "posegraph/compare.hpp"
#include "posegraph/edge_error.hpp"
#include "posegraph/false_loops.hpp"
#include "posegraph/g2o_reader.hpp"
#include "posegraph/g2o_writer.hpp"
#include "posegraph/solver.hpp"
#include "tools/command_registry.hpp"

namespace {

namespace pg = topomap::posegraph;

struct Options {
  std::string input;
  std::string output;
  bool json = false;
  pg::SolverOptions solver;
  std::string loss = "none";
  double loss_scale = 1.0;
  double false_loops = 0.0;
  std::uint64_t seed = 1;
  std::string compare;
};

pg::RobustLoss parse_loss(const std::string& name, double scale) {
  const std::map<std::string, pg::RobustLoss::Type> types = {{"none", pg::RobustLoss::Type::kNone},
                                                             {"huber", pg::RobustLoss::Type::kHuber},
                                                             {"cauchy", pg::RobustLoss::Type::kCauchy}};
  const auto found = types.find(name);
  if (found == types.end()) throw std::invalid_argument("--loss must be none, huber or cauchy, not " + name);
  if (!(scale > 0.0)) throw std::invalid_argument("--loss-scale must be positive");
  return {found->second, scale};
}

std::size_t count_loops(const pg::PoseGraph& graph) {
  std::size_t loops = 0;
  for (const pg::Edge& edge : graph.edges()) loops += edge.kind == pg::EdgeKind::kLoop ? 1 : 0;
  return loops;
}

std::size_t count_at_or_after(const std::vector<std::size_t>& indices, std::size_t first) {
  return static_cast<std::size_t>(
      std::count_if(indices.begin(), indices.end(), [first](std::size_t k) { return k >= first; }));
}

nlohmann::json distance_json(const pg::PoseDistance& d) {
  return {{"nodes", d.nodes},
          {"rms_translation_m", d.rms_translation},
          {"max_translation_m", d.max_translation},
          {"rms_rotation_rad", d.rms_rotation},
          {"max_rotation_rad", d.max_rotation}};
}

void print_text(const nlohmann::json& r) {
  std::cout << r["file"].get<std::string>() << ": " << r["dimension"].get<std::string>() << ", " << r["nodes"]
            << " nodes, " << r["edges"] << " edges (" << r["loop_edges"] << " loops, "
            << r["false_loops_added"] << " false loops added)\n"
            << "chi2 initial " << r["chi2_initial"].get<double>() << "  final "
            << r["chi2_final"].get<double>() << "  (rejected loops " << r["rejected_loops"]
            << ", of them false " << r["rejected_false_loops"] << ", chi2 over the kept edges "
            << r["chi2_final_kept"].get<double>() << ")\n"
            << "iterations " << r["iterations"] << "  seconds " << r["seconds"].get<double>() << "  usable "
            << (r["usable"].get<bool>() ? "yes" : "no") << " (" << r["message"].get<std::string>() << ")\n";
  for (const char* key : {"distance", "distance_aligned"}) {
    if (!r.contains(key)) continue;
    const nlohmann::json& d = r[key];
    std::cout << key << " to " << r["compare"].get<std::string>() << " over " << d["nodes"]
              << " nodes: translation rms " << d["rms_translation_m"].get<double>() << " m, max "
              << d["max_translation_m"].get<double>() << " m; rotation rms "
              << d["rms_rotation_rad"].get<double>() << " rad, max " << d["max_rotation_rad"].get<double>()
              << " rad\n";
  }
  if (r.contains("compare_chi2")) {
    std::cout << "chi2 of " << r["compare"].get<std::string>() << "'s edges: at its vertices "
              << r["compare_chi2"].get<double>() << ", at the result "
              << r["compare_chi2_at_result"].get<double>() << "\n";
  }
}

int run(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  pg::G2oReadOptions read_options;
  read_options.loop_loss = parse_loss(options.loss, options.loss_scale);
  pg::PoseGraph graph = pg::read_g2o(options.input, read_options);
  std::size_t false_loops = 0;
  const std::size_t true_edges = graph.edges().size();  // false loops are appended after these
  if (options.false_loops > 0.0) {
    pg::FalseLoopOptions corrupt;
    corrupt.fraction = options.false_loops;
    corrupt.seed = options.seed;
    corrupt.loss = read_options.loop_loss;
    false_loops = pg::add_false_loops(graph, corrupt);
  }
  const pg::SolveSummary summary = pg::solve(graph, options.solver);
  if (!options.output.empty()) pg::write_g2o(options.output, graph);

  nlohmann::json report = {{"file", options.input},
                           {"dimension", graph.dimension() == pg::Dimension::kSE2 ? "SE2" : "SE3"},
                           {"nodes", graph.nodes().size()},
                           {"edges", graph.edges().size()},
                           {"loop_edges", count_loops(graph)},
                           {"false_loops_added", false_loops},
                           {"loss", options.loss},
                           {"chi2_initial", summary.chi2_initial},
                           {"chi2_final", summary.chi2_final},
                           {"objective_initial", summary.objective_initial},
                           {"objective_final", summary.objective_final},
                           {"iterations", summary.iterations},
                           {"rejected_loops", summary.rejected_edges.size()},
                           {"rejected_false_loops", count_at_or_after(summary.rejected_edges, true_edges)},
                           {"chi2_final_kept", summary.chi2_final_kept},
                           {"seconds", summary.seconds},
                           {"usable", summary.usable},
                           {"message", summary.message}};
  if (!options.compare.empty()) {
    report["compare"] = options.compare;
    const pg::PoseGraph reference = pg::read_g2o(options.compare);
    report["distance"] = distance_json(pg::pose_distance(reference, graph));
    report["distance_aligned"] = distance_json(pg::pose_distance(reference, graph, true));
    report["compare_chi2_at_result"] = pg::chi2_with_poses_of(reference, graph);
    report["compare_chi2"] = pg::chi2(reference);
  }
  report["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.json) {
    std::cout << report.dump() << "\n";
  } else {
    print_text(report);
  }
  return summary.usable ? 0 : 3;
}

const bool registered = topomap::tools::register_command(
    {"pgo", "optimise a g2o pose graph (SE(3) or SE(2)) and report g2o's chi2", 60, [](CLI::App& sub) {
       auto opt = std::make_shared<Options>();
       sub.add_option("input", opt->input, "g2o file to optimise")->required()->check(CLI::ExistingFile);
       sub.add_option("--out", opt->output, "write the optimised graph here (g2o)");
       sub.add_flag("--json", opt->json, "print one JSON object instead of text");
       sub.add_option("--iterations", opt->solver.max_iterations, "maximum solver iterations")
           ->capture_default_str();
       sub.add_option("--threads", opt->solver.num_threads, "solver threads")->capture_default_str();
       sub.add_option("--time-limit", opt->solver.max_seconds, "solver time limit, seconds");
       sub.add_option("--function-tolerance", opt->solver.function_tolerance,
                      "stop when the relative cost decrease of a step falls below this")
           ->capture_default_str();
       sub.add_option("--initial-radius", opt->solver.initial_trust_region_radius,
                      "first Levenberg-Marquardt trust-region radius (large: near Gauss-Newton)");
       sub.add_option("--loss", opt->loss,
                      "robust loss on loop edges (edges i -> j, j != i + 1): "
                      "none, huber or cauchy")
           ->capture_default_str();
       sub.add_option("--loss-scale", opt->loss_scale, "loss scale, whitened error units")
           ->capture_default_str();
       sub.add_option("--reject-chi2", opt->solver.reject_loop_chi2,
                      "after solving, drop loop edges with chi2 above this and solve again (0: never)");
       sub.add_option("--false-loops", opt->false_loops,
                      "experiment: first add this fraction (of the edge count) of random false loop edges");
       sub.add_option("--seed", opt->seed, "seed for --false-loops")->capture_default_str();
       sub.add_option("--compare", opt->compare,
                      "g2o file whose vertices the result is compared with, as is and rigidly aligned")
           ->check(CLI::ExistingFile);
       sub.add_flag("--verbose", opt->solver.verbose, "print the solver's iterations");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
