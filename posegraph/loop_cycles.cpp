#include "posegraph/loop_cycles.hpp"

#include <Eigen/Cholesky>
#include <limits>

namespace topomap::posegraph {

namespace {

/// Ad(G^-1) C Ad(G^-1)^T: a right perturbation's covariance moved from a factor's frame to the frame at
/// the end of the product, G being the product of the factors after it.
Matrix6d moved(const Matrix6d& covariance, const Eigen::Isometry3d& G) {
  const Matrix6d ad = adjoint(G.inverse());
  return ad * covariance * ad.transpose();
}

/// d^T S^-1 d over the given slots.
template <int N>
double restricted(const Vector6d& delta, const Matrix6d& S, const int (&slot)[N]) {
  Eigen::Matrix<double, N, 1> d;
  Eigen::Matrix<double, N, N> s;
  for (int r = 0; r < N; ++r) {
    d(r) = delta(slot[r]);
    for (int c = 0; c < N; ++c) s(r, c) = S(slot[r], slot[c]);
  }
  return d.dot(s.ldlt().solve(d));
}

}  // namespace

double cycle_chi2(const Cycle& cycle, Dimension dimension) {
  if (!cycle.testable) return std::numeric_limits<double>::infinity();
  if (dimension == Dimension::kSE2) return restricted<3>(cycle.delta, cycle.S, {0, 1, 5});
  return restricted<6>(cycle.delta, cycle.S, {0, 1, 2, 3, 4, 5});
}

double rotation_chi2(const Cycle& cycle, Dimension dimension) {
  if (!cycle.testable) return std::numeric_limits<double>::infinity();
  if (dimension == Dimension::kSE2) return restricted<1>(cycle.delta, cycle.S, {5});
  return restricted<3>(cycle.delta, cycle.S, {3, 4, 5});
}

std::vector<LoopEnds> loop_ends(const PoseGraph& graph) {
  std::vector<LoopEnds> loops;
  for (std::size_t k = 0; k < graph.edges().size(); ++k) {
    const Edge& edge = graph.edges()[k];
    if (edge.kind != EdgeKind::kLoop) continue;
    LoopEnds loop;
    loop.edge = k;
    loop.a = graph.index_of(edge.from);
    loop.b = graph.index_of(edge.to);
    if (loop.a == loop.b) continue;
    loop.Z = edge.T_from_to;
    loop.covariance = edge_covariance(edge, graph.dimension());
    if (loop.a > loop.b) {
      // (Z exp(xi))^-1 = Z^-1 exp(-Ad(Z) xi).
      const Matrix6d ad = adjoint(loop.Z);
      loop.covariance = ad * loop.covariance * ad.transpose();
      loop.Z = loop.Z.inverse();
      std::swap(loop.a, loop.b);
    }
    loop.adjoint_Z = adjoint(loop.Z);
    loops.push_back(loop);
  }
  return loops;
}

Cycle loop_chain_cycle(const OdometryChain& chain, const LoopEnds& loop, const CovarianceScale& scale) {
  Cycle cycle;
  if (!chain.same_stretch(loop.a, loop.b)) return cycle;
  cycle.testable = true;
  const Eigen::Isometry3d A2 = chain.relative(loop.a, loop.b);
  const Matrix6d inverse = loop.adjoint_Z * scaled(loop.covariance, scale) * loop.adjoint_Z.transpose();
  cycle.S = moved(inverse, A2) + chain.relative_covariance(loop.a, loop.b, scale);
  cycle.delta = log_near_identity(loop.Z.inverse() * A2);
  return cycle;
}

double loop_chain_chi2(const OdometryChain& chain, const LoopEnds& loop, Dimension dimension,
                       const CovarianceScale& scale) {
  return cycle_chi2(loop_chain_cycle(chain, loop, scale), dimension);
}

Cycle loop_pair_cycle(const OdometryChain& chain, const LoopEnds& i, const LoopEnds& j,
                      const CovarianceScale& scale) {
  Cycle cycle;
  if (!chain.same_stretch(i.a, j.a) || !chain.same_stretch(i.b, j.b)) return cycle;
  cycle.testable = true;
  const Eigen::Isometry3d A2 = chain.relative(i.a, j.a);
  const Eigen::Isometry3d A4 = chain.relative(j.b, i.b);
  const Eigen::Isometry3d G2 = j.Z * A4;  // the factors after A2
  const Eigen::Isometry3d G1 = A2 * G2;   // the factors after A1 = Z_i^-1
  const Matrix6d inverse_i = i.adjoint_Z * scaled(i.covariance, scale) * i.adjoint_Z.transpose();
  cycle.S = moved(inverse_i, G1) + moved(chain.relative_covariance(i.a, j.a, scale), G2) +
            moved(scaled(j.covariance, scale), A4) + chain.relative_covariance(j.b, i.b, scale);
  cycle.delta = log_near_identity(i.Z.inverse() * G1);
  return cycle;
}

double loop_pair_chi2(const OdometryChain& chain, const LoopEnds& i, const LoopEnds& j, Dimension dimension,
                      const CovarianceScale& scale) {
  return cycle_chi2(loop_pair_cycle(chain, i, j, scale), dimension);
}

}  // namespace topomap::posegraph
