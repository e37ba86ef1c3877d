#pragma once
/// \file
/// Internal to posegraph/ (included by its .cpp files only): a Ceres problem mirroring a pose graph.
/// Ceres is only forward-declared here.

#include <memory>
#include <vector>

#include "posegraph/pose_graph.hpp"

namespace ceres {
class Problem;
class Manifold;
}  // namespace ceres

namespace topomap::posegraph::internal {

/// Parameter blocks per node (SE(3): position and quaternion on EigenQuaternionManifold; SE(2):
/// x, y, yaw), one residual block per used edge, the gauge nodes (gauge_nodes()) constant. Poses are copied
/// in on construction and out with write_back().
class CeresProblem {
 public:
  /// `use_edge[k]` says whether graph.edges()[k] is part of the problem; empty means all. Without
  /// `with_losses` every edge is plain least squares, whatever its RobustLoss.
  CeresProblem(const PoseGraph& graph, const std::vector<bool>& use_edge = {}, bool with_losses = true);
  ~CeresProblem();
  CeresProblem(const CeresProblem&) = delete;
  CeresProblem& operator=(const CeresProblem&) = delete;

  ceres::Problem& problem() { return *problem_; }
  void write_back(PoseGraph& graph) const;

 private:
  /// SE(3) uses position (3) and quaternion (4, x y z w); SE(2) keeps (x, y, yaw) in `position`.
  struct NodeState {
    double position[3];
    double quaternion[4];
  };

  void load(std::size_t node_index);
  void add_residual(const Edge& edge, bool with_loss);
  void hold(std::size_t node_index);

  const PoseGraph& graph_;
  std::vector<NodeState> states_;  // never resized: Ceres holds pointers into it
  std::unique_ptr<ceres::Manifold> quaternion_manifold_;
  std::unique_ptr<ceres::Problem> problem_;
};

}  // namespace topomap::posegraph::internal
