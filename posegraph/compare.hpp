#pragma once
/// \file
/// How far apart two solutions of the same graph are.

#include <cstddef>

#include "posegraph/pose_graph.hpp"

namespace topomap::posegraph {

/// Distances between the poses of the nodes two graphs share (matched by id).
struct PoseDistance {
  bool aligned = false;          ///< b was first moved rigidly onto a (see pose_distance)
  std::size_t nodes = 0;         ///< nodes compared
  double rms_translation = 0.0;  ///< metres
  double max_translation = 0.0;  ///< metres
  double rms_rotation = 0.0;     ///< radians, angle of R_a^T R_b
  double max_rotation = 0.0;     ///< radians
};

/// Without `align`, poses are compared in the world frame as they are: this includes any difference of
/// gauge, and holding one node fixed leaves a near-free rigid rotation about it when that node's edges
/// carry little rotational information. With `align`, b is first moved by the rigid transform that best
/// fits its node positions onto a's (least squares, Umeyama's method without scale), as for an absolute
/// trajectory error, so that what remains is the difference in shape.
/// Throws std::invalid_argument when the graphs share no node (or fewer than 3 when aligning).
PoseDistance pose_distance(const PoseGraph& a, const PoseGraph& b, bool align = false);

/// g2o chi2 of `graph`'s edges evaluated at the poses `poses` holds for the same node ids (nodes it
/// lacks keep graph's poses): how well another solution explains this graph's measurements.
double chi2_with_poses_of(const PoseGraph& graph, const PoseGraph& poses);

}  // namespace topomap::posegraph
