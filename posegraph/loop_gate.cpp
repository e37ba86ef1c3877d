#include "posegraph/loop_gate.hpp"

#include <algorithm>

#include "posegraph/chi2_statistics.hpp"
#include "posegraph/edge_error.hpp"

namespace topomap::posegraph {

namespace {

using detail::kChi2Median3;
using detail::kChi2Median6;
using detail::median;

/// The residual level's floor, chi2 units: below it an exactly consistent graph would reject its loops
/// for rounding noise.
constexpr double kMinResidualLevel = 1e-9;
/// Fewer odometry edges than this give no median worth the name; every edge in use is taken instead.
constexpr std::size_t kMinOdometryEdges = 5;

}  // namespace

double residual_level(const PoseGraph& graph, const std::vector<bool>& use_edge) {
  std::vector<double> odometry, used;
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    const Edge& edge = graph.edges()[k];
    if (!use_edge.empty() && !use_edge[k]) continue;
    const double s = edge_chi2(graph, edge);
    used.push_back(s);
    if (edge.kind == EdgeKind::kOdometry) odometry.push_back(s);
  }
  const double m = graph.dimension() == Dimension::kSE2 ? kChi2Median3 : kChi2Median6;
  const double level = median(odometry.size() >= kMinOdometryEdges ? odometry : used) / m;
  return std::max(level, kMinResidualLevel);
}

std::vector<std::size_t> gate_loops(const PoseGraph& graph, const LoopGate& gate,
                                    const std::vector<bool>& use_edge) {
  std::vector<std::size_t> rejected;
  if (!gate.active()) return rejected;
  const double calibrated = gate.calibrated > 0.0 ? gate.calibrated * residual_level(graph, use_edge) : 0.0;
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    const Edge& edge = graph.edges()[k];
    if (edge.kind != EdgeKind::kLoop) continue;
    const double s = edge_chi2(graph, edge);
    if ((gate.chi2 > 0.0 && s > gate.chi2) || (calibrated > 0.0 && s > calibrated)) rejected.push_back(k);
  }
  return rejected;
}

}  // namespace topomap::posegraph
