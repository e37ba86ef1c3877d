// `topomap pgo IN.g2o --out OUT.g2o [--json]`: optimises a g2o pose graph and reports g2o's chi2.
// Exit status: 0 converged, 1 error (nothing written), 105 a refused option value (CLI11; 109 an unknown
// option), 3 no usable solution,
// 4 stopped on the iteration cap or the time limit before converging (3 and 4 write no --out; 4 does with
// --keep-unconverged).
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

#include "io/atomic_file.hpp"
#include "posegraph/chi2_statistics.hpp"
#include "posegraph/compare.hpp"
#include "posegraph/components.hpp"
#include "posegraph/edge_error.hpp"
#include "posegraph/false_loops.hpp"
#include "posegraph/g2o_reader.hpp"
#include "posegraph/g2o_writer.hpp"
#include "posegraph/solver.hpp"
#include "tools/command_registry.hpp"
#include "tools/option_checks.hpp"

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
  std::string false_loop_kind = "random";
  std::uint64_t seed = 1;
  std::string compare;
  bool keep_unconverged = false;
};

/// Exit statuses besides 0 (converged) and 1 (an error, from tools/main.cpp).
constexpr int kExitNotUsable = 3;
constexpr int kExitNotConverged = 4;

// The option's allowed names; CLI11's IsMember refuses others before the command runs.
const std::map<std::string, pg::RobustLoss::Type> kLosses = {{"none", pg::RobustLoss::Type::kNone},
                                                             {"huber", pg::RobustLoss::Type::kHuber},
                                                             {"cauchy", pg::RobustLoss::Type::kCauchy}};
const std::map<std::string, pg::FalseLoopKind> kFalseLoopKinds = {
    {"random", pg::FalseLoopKind::kRandom}, {"near-identity", pg::FalseLoopKind::kNearIdentity}};

/// Before anything is read: --out must not be the input graph or the --compare graph.
void check_paths(const Options& options) {
  std::vector<topomap::io::NamedPath> inputs = {{"input graph", options.input}};
  if (!options.compare.empty()) inputs.push_back({"--compare", options.compare});
  std::vector<topomap::io::NamedPath> outputs;
  if (!options.output.empty()) outputs.push_back({"--out", options.output});
  topomap::io::require_distinct_paths(inputs, outputs);
}

/// Before solving: the --compare graph (none when not comparing), which must have the input's dimension
/// and node ids; read_g2o refuses a path that is not a regular file.
std::optional<pg::PoseGraph> read_reference(const Options& options, const pg::PoseGraph& graph) {
  if (options.compare.empty()) return std::nullopt;
  pg::PoseGraph reference = pg::read_g2o(options.compare);
  const std::string problem = pg::comparability_problem(graph, reference, options.input, options.compare);
  if (!problem.empty()) throw std::invalid_argument("--compare: " + problem);
  return reference;
}

std::string component_sizes(const pg::Components& components) {
  std::string sizes;
  const std::size_t shown = std::min<std::size_t>(components.count(), 5);
  for (std::size_t c = 0; c < shown; ++c) sizes += (c ? ", " : "") + std::to_string(components.sizes[c]);
  return sizes + (shown < components.count() ? ", ..." : "");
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

/// The chi2 of the loop edges the solve kept, at the result: how a threshold for --reject-chi2 or
/// --reject-calibrated compares with what the graph's true loops reach. Edges from `first_false` on are
/// the false loops added by --false-loops; "max_false" is the largest chi2 among those kept (null if none).
nlohmann::json loop_chi2_json(const pg::PoseGraph& graph, const std::vector<std::size_t>& rejected,
                              std::size_t first_false) {
  std::vector<double> kept;
  double max_true = 0.0;
  nlohmann::json max_false = nullptr;
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    const pg::Edge& edge = graph.edges()[k];
    if (edge.kind != pg::EdgeKind::kLoop || std::binary_search(rejected.begin(), rejected.end(), k)) continue;
    const double chi2 = pg::edge_chi2(graph, edge);
    kept.push_back(chi2);
    if (k < first_false)
      max_true = std::max(max_true, chi2);
    else
      max_false = max_false.is_null() ? chi2 : std::max(max_false.get<double>(), chi2);
  }
  // The same upper median as the loop gates' statistics; null rather than 0 when no loop was kept.
  const nlohmann::json median =
      kept.empty() ? nlohmann::json(nullptr) : nlohmann::json(pg::detail::median(kept));
  return {{"kept", kept.size()}, {"median", median}, {"max_true", max_true}, {"max_false", max_false}};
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
            << "iterations " << r["iterations"] << "  seconds " << r["seconds"].get<double>()
            << "  converged " << (r["converged"].get<bool>() ? "yes" : "no") << "  usable "
            << (r["usable"].get<bool>() ? "yes" : "no") << " (" << r["message"].get<std::string>() << ")\n";
  for (const char* key : {"distance", "distance_aligned"}) {
    if (!r.contains(key)) continue;  // distance_aligned needs 3 nodes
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
  read_options.loop_loss = {kLosses.at(options.loss), options.loss_scale};
  check_paths(options);
  pg::PoseGraph graph = pg::read_g2o(options.input, read_options);
  const std::optional<pg::PoseGraph> reference = read_reference(options, graph);
  const pg::Components components = pg::connected_components(graph);
  if (components.count() > 1) {
    std::cerr << "topomap pgo: warning: " << options.input << " has " << components.count()
              << " connected components (nodes: " << component_sizes(components)
              << "); each is held at its first node, so where they lie relative to each other is not "
                 "measured\n";
  }
  std::size_t false_loops = 0;
  const std::size_t true_edges = graph.edges().size();  // false loops are appended after these
  if (options.false_loops > 0.0) {
    pg::FalseLoopOptions corrupt;
    corrupt.kind = kFalseLoopKinds.at(options.false_loop_kind);
    corrupt.fraction = options.false_loops;
    corrupt.seed = options.seed;
    corrupt.loss = read_options.loop_loss;
    false_loops = pg::add_false_loops(graph, corrupt);
  }
  const pg::SolveSummary summary = pg::solve(graph, options.solver);
  const int status = !summary.usable ? kExitNotUsable : !summary.converged ? kExitNotConverged : 0;
  const bool write = !options.output.empty() && summary.usable && (status == 0 || options.keep_unconverged);
  if (write) pg::write_g2o(options.output, graph);
  if (!options.output.empty() && !write) {
    std::cerr << "topomap pgo: " << (summary.usable ? "not converged" : "no usable solution") << " ("
              << summary.message << "): " << options.output << " not written\n";
  }

  nlohmann::json report = {
      {"file", options.input},
      {"dimension", graph.dimension() == pg::Dimension::kSE2 ? "SE2" : "SE3"},
      {"nodes", graph.nodes().size()},
      {"edges", graph.edges().size()},
      {"components", summary.components},
      {"loop_edges", count_loops(graph)},
      {"false_loops_added", false_loops},
      {"false_loop_kind", options.false_loop_kind},
      {"loss", options.loss},
      {"chi2_initial", summary.chi2_initial},
      {"chi2_final", summary.chi2_final},
      {"objective_initial", summary.objective_initial},
      {"objective_final", summary.objective_final},
      {"iterations", summary.iterations},
      {"rejected_loops", summary.rejected_edges.size()},
      {"rejected_false_loops", count_at_or_after(summary.rejected_edges, true_edges)},
      {"rejected_inconsistent", summary.inconsistent_edges.size()},
      {"rejected_inconsistent_false", count_at_or_after(summary.inconsistent_edges, true_edges)},
      {"consistency_pairs_tested", summary.consistency_pairs_tested},
      {"consistency_disagreement_rejected", summary.consistency_disagreement_rejected},
      {"consistency_seconds", summary.consistency_seconds},
      {"consistency_greedy_components", summary.consistency_greedy_components},
      {"consistency_translation_scale", summary.consistency_translation_scale},
      {"consistency_rotation_scale", summary.consistency_rotation_scale},
      {"chi2_final_kept", summary.chi2_final_kept},
      {"gate_rounds", summary.gate_rounds},
      {"residual_level", summary.residual_level},
      {"loop_chi2", loop_chi2_json(graph, summary.rejected_edges, true_edges)},
      {"seconds", summary.seconds},
      {"converged", summary.converged},
      {"usable", summary.usable && summary.converged},
      {"written", write},
      {"message", summary.message}};
  if (reference) {
    report["compare"] = options.compare;
    report["distance"] = distance_json(pg::pose_distance(*reference, graph));
    if (reference->nodes().size() >= 3) {
      report["distance_aligned"] = distance_json(pg::pose_distance(*reference, graph, true));
    }
    report["compare_chi2_at_result"] = pg::chi2_with_poses_of(*reference, graph);
    report["compare_chi2"] = pg::chi2(*reference);
  }
  report["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.json) {
    std::cout << report.dump() << "\n";
  } else {
    print_text(report);
  }
  return status;
}

const char* const kFooter =
    "Exit status: 0 converged; 1 error (a bad file or path; nothing written); 105 an option value refused "
    "before anything is read (not a finite number, out of the range shown above, a missing input file), "
    "other codes above 100 the parser's (109 an unknown option); 3 no usable solution; "
    "4 stopped on --iterations or --time-limit before converging. On 3 and 4 --out is not written "
    "(4: unless --keep-unconverged). JSON: \"converged\" says whether the solver stopped on a "
    "convergence test, \"usable\" is true only for a converged, finite solution, \"components\" counts "
    "the connected components (more than one: a warning, and each component held at its first node).";

const bool registered = topomap::tools::register_command(
    {"pgo", "optimise a g2o pose graph (SE(3) or SE(2)) and report g2o's chi2", 60, [](CLI::App& sub) {
       using topomap::tools::finite_in;
       sub.footer(kFooter);
       auto opt = std::make_shared<Options>();
       sub.add_option("input", opt->input, "g2o file to optimise")->required()->check(CLI::ExistingFile);
       sub.add_option("--out", opt->output,
                      "write the optimised graph here (g2o; replaced atomically; default: not written)");
       sub.add_flag("--json", opt->json, "print one JSON object instead of text");
       sub.add_option("--iterations", opt->solver.max_iterations,
                      "iteration cap of each Levenberg-Marquardt solve; reaching it is exit status 4")
           ->check(finite_in(1, 1e6))
           ->capture_default_str();
       sub.add_option("--threads", opt->solver.num_threads, "solver threads")
           ->check(finite_in(1, 256))
           ->capture_default_str();
       sub.add_option("--time-limit", opt->solver.max_seconds,
                      "solver time limit; reaching it is exit status 4")
           ->check(finite_in(1e-3, 1e6, "s"));
       sub.add_option("--function-tolerance", opt->solver.function_tolerance,
                      "stop when the relative cost decrease of a step falls below this")
           ->check(finite_in(0, 0.1))
           ->capture_default_str();
       sub.add_option("--initial-radius", opt->solver.initial_trust_region_radius,
                      "first Levenberg-Marquardt trust-region radius (large: near Gauss-Newton)")
           ->check(finite_in(1e-6, 1e16));
       sub.add_option("--loss", opt->loss,
                      "robust loss on loop edges (edges i -> j, j != i + 1): "
                      "none, huber or cauchy")
           ->check(CLI::IsMember({"none", "huber", "cauchy"}))
           ->capture_default_str();
       sub.add_option("--loss-scale", opt->loss_scale, "loss scale, whitened error units")
           ->check(finite_in(1e-9, 1e9))
           ->capture_default_str();
       sub.add_option("--reject-chi2", opt->solver.reject_loop_chi2,
                      "after solving, drop loop edges with chi2 above this and solve again (0: never)")
           ->check(finite_in(0, 1e12));
       sub.add_option("--reject-calibrated", opt->solver.reject_loop_calibrated,
                      "also drop loop edges with chi2 above this many times the graph's own residual level "
                      "(median odometry chi2 / that of a chi-squared variable; 0: never)")
           ->check(finite_in(0, 1e12));
       sub.add_option(
              "--reject-inconsistent", opt->solver.reject_inconsistent,
              "before solving, drop loops whose cycle with the odometry chain, or with nearby loops "
              "through it, has chi2 above this, the information's translation and rotation variances "
              "rescaled so that the median cycle of two nearby loops has a chi-squared variable's median; "
              "keeps the largest mutually consistent set (0: never; 300 caught the benchmarks' false loops)")
           ->check(finite_in(0, 1e12))
           ->capture_default_str();
       sub.add_option("--consistency-window", opt->solver.consistency_window,
                      "--reject-inconsistent compares two loops when both pairs of ends lie within this many "
                      "odometry steps")
           ->check(finite_in(1, 1e6))
           ->capture_default_str();
       sub.add_option("--chain-disagreement", opt->solver.max_chain_disagreement,
                      "--reject-inconsistent also drops a loop within the window whose translation disagrees "
                      "with the odometry between its ends by more than this fraction of the distance "
                      "travelled (0: not this test)")
           ->check(finite_in(0, 1e6))
           ->capture_default_str();
       sub.add_option("--false-loops", opt->false_loops,
                      "experiment: first add this fraction (of the edge count) of false loop edges")
           ->check(finite_in(0, 1));
       sub.add_option("--false-loop-kind", opt->false_loop_kind,
                      "random (random relative pose) or near-identity (perceptual aliasing: "
                      "'the same place' between two random nodes)")
           ->check(CLI::IsMember({"random", "near-identity"}))
           ->capture_default_str();
       sub.add_option("--seed", opt->seed, "seed for --false-loops")
           ->check(finite_in(0, 1e18))
           ->capture_default_str();
       sub.add_option("--compare", opt->compare,
                      "g2o file with the same dimension and node ids whose vertices the result is "
                      "compared with, as is and rigidly aligned (default: no comparison)")
           ->check(CLI::ExistingFile);
       sub.add_flag("--keep-unconverged", opt->keep_unconverged,
                    "write --out even when the solve stopped before converging (exit status still 4)");
       sub.add_flag("--verbose", opt->solver.verbose, "print the solver's iterations");
       return std::function<int()>([opt] { return run(*opt); });
     }});

}  // namespace
