#pragma once
/// \file
/// A pose graph: nodes with poses in a common `world` frame, and edges measuring the relative pose of
/// two nodes. It is only data; posegraph/solver.hpp optimises it.

#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace topomap::posegraph {

using NodeId = std::int64_t;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// SE(3) graphs optimise 6 degrees of freedom per node; SE(2) graphs optimise x, y and yaw and keep
/// z = 0, roll = pitch = 0 (poses are still handed out as Eigen::Isometry3d).
enum class Dimension { kSE2, kSE3 };

/// Odometry edges join consecutive nodes; loop edges come from place recognition and may be wrong,
/// which is why they, and only they, may carry a robust loss.
enum class EdgeKind { kOdometry, kLoop };

/// A robust loss on an edge's squared whitened error s = e^T Omega e (chi2 units).
/// Huber: rho(s) = s for s <= scale^2, else 2 scale sqrt(s) - scale^2.
/// Cauchy: rho(s) = scale^2 log(1 + s / scale^2). `scale` is in whitened (unit-less) error units.
struct RobustLoss {
  enum class Type { kNone, kHuber, kCauchy };
  Type type = Type::kNone;
  double scale = 1.0;

  static RobustLoss none() { return {}; }
  static RobustLoss huber(double scale) { return {Type::kHuber, scale}; }
  static RobustLoss cauchy(double scale) { return {Type::kCauchy, scale}; }
};

struct Node {
  NodeId id = 0;
  Eigen::Isometry3d T_world_node = Eigen::Isometry3d::Identity();
  bool fixed = false;  ///< held constant by the solver
};

/// A measurement T_from_to of the pose of node `to` in the frame of node `from`.
/// `information` is the inverse covariance of the error [translation (m); vec(q) of the rotation
/// error] (g2o's EDGE_SE3:QUAT order). For SE(2) graphs only rows/columns 0, 1 (x, y) and 5 (yaw, in
/// radians) are used: see embed_se2_information().
struct Edge {
  NodeId from = 0;
  NodeId to = 0;
  Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();
  Matrix6d information = Matrix6d::Identity();
  EdgeKind kind = EdgeKind::kOdometry;
  RobustLoss loss;  ///< always none for odometry edges
};

/// Nodes are kept in insertion order; ids are arbitrary but unique. Edges must join existing nodes.
/// Gauge: the nodes marked fixed are held; when none is, the first node added is held.
class PoseGraph {
 public:
  explicit PoseGraph(Dimension dimension = Dimension::kSE3) : dimension_(dimension) {}

  Dimension dimension() const { return dimension_; }

  /// Adds a node; throws std::invalid_argument for a duplicate id or a non-finite pose. For SE(2)
  /// graphs the pose is projected to the plane (z, roll and pitch dropped).
  void add_node(NodeId id, const Eigen::Isometry3d& T_world_node, bool fixed = false);
  /// Throws std::invalid_argument for an unknown node, a self-edge, a non-finite measurement or a
  /// non-symmetric or indefinite information matrix.
  void add_odometry_edge(NodeId from, NodeId to, const Eigen::Isometry3d& T_from_to,
                         const Matrix6d& information);
  void add_loop_edge(NodeId from, NodeId to, const Eigen::Isometry3d& T_from_to, const Matrix6d& information,
                     RobustLoss loss);
  /// Adds an edge as given (kind and loss included); the two functions above call it.
  void add_edge(const Edge& edge);

  bool has_node(NodeId id) const { return index_.count(id) != 0; }
  /// Throws std::out_of_range for an unknown id.
  const Eigen::Isometry3d& pose(NodeId id) const;
  void set_pose(NodeId id, const Eigen::Isometry3d& T_world_node);
  void set_fixed(NodeId id, bool fixed);

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Edge>& edges() const { return edges_; }
  /// Position of a node in nodes(); throws std::out_of_range for an unknown id.
  std::size_t index_of(NodeId id) const;
  /// Whether this node is held by the class comment's rule, which is the solver's gauge for a connected
  /// graph; for a graph in several components the solver also holds the first node of each component
  /// without a fixed node (gauge_nodes(), posegraph/components.hpp).
  bool is_held(std::size_t node_index) const;

 private:
  Dimension dimension_;
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::unordered_map<NodeId, std::size_t> index_;
  std::size_t fixed_count_ = 0;
};

}  // namespace topomap::posegraph
