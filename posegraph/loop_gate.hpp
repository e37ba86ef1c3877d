#pragma once
/// \file
/// The chi2 gate on loop edges after a solve (SolverOptions::reject_loop_chi2 and
/// reject_loop_calibrated), and the graph's own residual level that the calibrated gate is measured in.

#include <cstddef>
#include <vector>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

/// The graph's residual level at its current poses: the median over its odometry edges (or over every
/// edge `use_edge` selects, when it has fewer than 5 odometry edges) of chi2 / m, where m is the median of
/// a chi-squared variable with the edge's degrees of freedom (5.348 for SE(3)'s 6, 2.366 for SE(2)'s 3).
/// About 1 when the information matrices state the real noise; 0.023 on sphere2500 and 1.3e-5 on
/// parking-garage, whose information understates their accuracy. Odometry edges are used because they
/// are never false loops. Never below 1e-9 (an exact graph would otherwise reject every loop).
double residual_level(const PoseGraph& graph, const std::vector<bool>& use_edge);

struct LoopGate {
  double chi2 = 0.0;        ///< reject a loop whose chi2 exceeds this (0: no such test)
  double calibrated = 0.0;  ///< reject a loop whose chi2 exceeds this x residual_level (0: no such test)
  bool active() const { return chi2 > 0.0 || calibrated > 0.0; }
};

/// Tests every loop edge at the graph's current poses; returns the indices (into graph.edges()) of those
/// the gate rejects, in increasing order. `use_edge` says which edges the residual level is taken over.
std::vector<std::size_t> gate_loops(const PoseGraph& graph, const LoopGate& gate,
                                    const std::vector<bool>& use_edge);

}  // namespace topomap::posegraph
