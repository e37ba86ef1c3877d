#include "posegraph/false_loops.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "posegraph/se2.hpp"

namespace topomap::posegraph {

namespace {

double median_translation(const PoseGraph& graph) {
  std::vector<double> lengths;
  for (const Edge& edge : graph.edges()) lengths.push_back(edge.T_from_to.translation().norm());
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

/// A uniformly distributed unit quaternion (Shoemake's method).
Eigen::Quaterniond random_rotation(std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u1 = unit(random), u2 = 2.0 * M_PI * unit(random), u3 = 2.0 * M_PI * unit(random);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
}

Eigen::Isometry3d random_measurement(const PoseGraph& graph, double range, std::mt19937_64& random) {
  std::uniform_real_distribution<double> offset(-range, range);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double z = offset(random), y = offset(random), x = offset(random);  // a fixed order of draws
  T.translation() = Eigen::Vector3d(x, y, z);
  if (graph.dimension() == Dimension::kSE2) {
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    return planar_pose(T.translation().x(), T.translation().y(), yaw(random));
  }
  T.linear() = random_rotation(random).toRotationMatrix();
  return T;
}

/// Half-widths of kNearIdentity's measurement: translation per component as a fraction of the median
/// edge length, rotation angle in radians.
constexpr double kNearIdentityTranslation = 0.05;
constexpr double kNearIdentityAngle = 0.05;

Eigen::Isometry3d near_identity_measurement(const PoseGraph& graph, double median, std::mt19937_64& random) {
  std::uniform_real_distribution<double> offset(-kNearIdentityTranslation * median,
                                                kNearIdentityTranslation * median);
  std::uniform_real_distribution<double> angle(-kNearIdentityAngle, kNearIdentityAngle);
  const double x = offset(random), y = offset(random), z = offset(random), a = angle(random);
  if (graph.dimension() == Dimension::kSE2) return planar_pose(x, y, a);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector3d axis(normal(random), normal(random), normal(random));
  if (!(axis.norm() > 0.0)) axis = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace

std::size_t add_false_loops(PoseGraph& graph, const FalseLoopOptions& options) {
  const std::size_t node_count = graph.nodes().size();
  if (node_count < 3 || graph.edges().empty()) {
    throw std::invalid_argument("false loops need a graph with at least 3 nodes and one edge");
  }
  if (!(options.fraction >= 0.0 && options.fraction <= 1.0)) {
    throw std::invalid_argument("false-loop fraction must be in [0, 1]");
  }
  std::set<std::pair<std::size_t, std::size_t>> joined;
  for (const Edge& edge : graph.edges()) {
    const std::size_t i = graph.index_of(edge.from), j = graph.index_of(edge.to);
    joined.insert({std::min(i, j), std::max(i, j)});
  }
  const double median = median_translation(graph);
  const double range = options.translation_range > 0.0 ? options.translation_range : median;
  const std::size_t edge_count = graph.edges().size();
  const auto wanted =
      static_cast<std::size_t>(std::lround(options.fraction * static_cast<double>(edge_count)));
  if (wanted > node_count * (node_count - 1) / 2 - joined.size()) {
    throw std::invalid_argument("not enough unjoined node pairs for the false loops asked for");
  }
  std::mt19937_64 random(options.seed);
  std::uniform_int_distribution<std::size_t> pick_node(0, node_count - 1), pick_edge(0, edge_count - 1);
  std::size_t added = 0;
  while (added < wanted) {
    const std::size_t i = pick_node(random), j = pick_node(random);
    if (i == j || !joined.insert({std::min(i, j), std::max(i, j)}).second) continue;
    const Matrix6d information = graph.edges()[pick_edge(random)].information;
    const Eigen::Isometry3d measurement = options.kind == FalseLoopKind::kNearIdentity
                                              ? near_identity_measurement(graph, median, random)
                                              : random_measurement(graph, range, random);
    graph.add_loop_edge(graph.nodes()[i].id, graph.nodes()[j].id, measurement, information, options.loss);
    ++added;
  }
  return added;
}

}  // namespace topomap::posegraph
