#pragma once
/// \file
/// How far apart two solutions of the same graph are.

#include <cstddef>
#include <string>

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

/// Why two graphs cannot be compared node by node: they differ in dimension (SE(2) against SE(3)) or in
/// their node ids (the message names a node one has and the other lacks, and both counts). Empty when
/// they can. `name_a` and `name_b` stand for the graphs in the message.
std::string comparability_problem(const PoseGraph& a, const PoseGraph& b, const std::string& name_a = "a",
                                  const std::string& name_b = "b");

/// Without `align`, poses are compared in the world frame as they are: this includes any difference of
/// gauge, and holding one node fixed leaves a near-free rigid rotation about it when that node's edges
/// carry little rotational information. With `align`, b is first moved by the rigid transform that best
/// fits its node positions onto a's (least squares, Umeyama's method without scale), as for an absolute
/// trajectory error, so that what remains is the difference in shape.
/// Throws std::invalid_argument when comparability_problem() names one, or when aligning fewer than 3
/// nodes.
PoseDistance pose_distance(const PoseGraph& a, const PoseGraph& b, bool align = false);

/// g2o chi2 of `graph`'s edges evaluated at the poses `poses` holds for the same node ids (nodes it
/// lacks keep graph's poses): how well another solution explains this graph's measurements.
double chi2_with_poses_of(const PoseGraph& graph, const PoseGraph& poses);

}  // namespace topomap::posegraph
