// Overlap LP against brute-force vertex enumeration and known boxes; the sweep against all pairs.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <set>
#include <utility>

#include "mapping/connectivity.hpp"
#include "mapping/synthetic_map.hpp"

namespace topomap::mapping {
namespace {

struct Halfspaces {
  Eigen::MatrixX3d A;
  Eigen::VectorXd b;
};

/// Random bounded polytope around `centre`: the box faces plus random unit-normal planes.
Halfspaces random_polytope(std::mt19937& random, const Eigen::Vector3d& centre, int extra) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> reach(0.5, 2.0);
  Halfspaces h;
  h.A.resize(6 + extra, 3);
  h.b.resize(6 + extra);
  for (int k = 0; k < 6 + extra; ++k) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    if (k < 6) {
      n(k / 2) = k % 2 ? 1.0 : -1.0;
    } else {
      n = Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
    }
    h.A.row(k) = n.transpose();
    h.b(k) = n.dot(centre) + (k < 6 ? 2.0 : reach(random));
  }
  return h;
}

/// max s over all vertices of the 4-variable LP: every choice of four tight rows.
double brute_force_depth(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b) {
  const Eigen::Index n = A.rows();
  double best = -1e300;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j)
      for (Eigen::Index k = j + 1; k < n; ++k)
        for (Eigen::Index l = k + 1; l < n; ++l) {
          Eigen::Matrix4d M;
          Eigen::Vector4d h;
          const Eigen::Index rows[4] = {i, j, k, l};
          for (int r = 0; r < 4; ++r) {
            M.row(r) << A(rows[r], 0), A(rows[r], 1), A(rows[r], 2), 1.0;
            h(r) = b(rows[r]);
          }
          Eigen::FullPivLU<Eigen::Matrix4d> lu(M);
          if (!lu.isInvertible()) continue;
          const Eigen::Vector4d z = lu.solve(h);
          if (((A * z.head<3>()).array() + z(3) <= b.array() + 1e-9).all()) best = std::max(best, z(3));
        }
  return best;
}

Halfspaces stack(const Halfspaces& p, const Halfspaces& q) {
  Halfspaces h;
  h.A.resize(p.A.rows() + q.A.rows(), 3);
  h.A << p.A, q.A;
  h.b.resize(p.b.size() + q.b.size());
  h.b << p.b, q.b;
  return h;
}

TEST(DeepestPointLp, MatchesBruteForceOnRandomPairs) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-4.0, 4.0);
  DeepestPointLp lp;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d shift(offset(random), offset(random), offset(random));
    const Halfspaces p = random_polytope(random, Eigen::Vector3d(100.0, -50.0, 3.0), 6);
    const Halfspaces q = random_polytope(random, Eigen::Vector3d(100.0, -50.0, 3.0) + shift, 6);
    const DeepestPoint deepest = lp.solve(p.A, p.b, q.A, q.b);
    ASSERT_TRUE(deepest.solved) << "trial " << trial;
    const Halfspaces both = stack(p, q);
    EXPECT_NEAR(deepest.depth, brute_force_depth(both.A, both.b), 1e-9) << "trial " << trial;
    EXPECT_TRUE(((both.A * deepest.point).array() + deepest.depth <= both.b.array() + 1e-9).all());
  }
}

TEST(DeepestPointLp, KnownBoxes) {
  Halfspaces box;
  box.A.resize(6, 3);
  box.A << -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1;
  box.b.resize(6);
  box.b << 0, 2, 0, 2, 0, 2;  // [0,2]^3
  Halfspaces shifted = box;
  shifted.b << -1, 3, 0, 2, 0, 2;  // [1,3] x [0,2] x [0,2]
  DeepestPointLp lp;
  const DeepestPoint inside = lp.solve(box.A, box.b);
  EXPECT_NEAR(inside.depth, 1.0, 1e-12);
  EXPECT_NEAR((inside.point - Eigen::Vector3d(1, 1, 1)).norm(), 0.0, 1e-12);
  const DeepestPoint overlap = lp.solve(box.A, box.b, shifted.A, shifted.b);
  EXPECT_NEAR(overlap.depth, 0.5, 1e-12);
  EXPECT_NEAR(overlap.point.x(), 1.5, 1e-12);
  Halfspaces apart = box;
  apart.b << -3, 4, 0, 2, 0, 2;  // [3,4] x ...: a gap of 1 m along x
  EXPECT_NEAR(lp.solve(box.A, box.b, apart.A, apart.b).depth, -0.5, 1e-12);
}

TEST(DeepestPointLp, UnboundedIsNotSolved) {
  Eigen::MatrixX3d A(4, 3);
  A << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1;  // nothing bounds -x, -y, -z
  Eigen::VectorXd b = Eigen::VectorXd::Ones(4);
  DeepestPointLp lp;
  EXPECT_FALSE(lp.solve(A, b).solved);
}

TEST(UpdateConnectivity, SerpentineGridHasEightNeighbourEdges) {
  SyntheticMapOptions options;
  options.columns = 3;
  options.rows = 3;
  const TopoMap map = make_synthetic_map(options);
  // 3x3 grid: 6 horizontal + 6 vertical + 8 diagonal neighbour pairs.
  ASSERT_EQ(map.edges.size(), 20u);
  for (const OverlapEdge& edge : map.edges) {
    EXPECT_LT(edge.i, edge.j);
    EXPECT_TRUE(map.polytopes[edge.i].contains(edge.point_world, 1e-9));
    EXPECT_TRUE(map.polytopes[edge.j].contains(edge.point_world, 1e-9));
    EXPECT_NEAR(edge.depth, 1.0, 1e-9);  // boxes 10 m wide, 8 m apart: 2 m of overlap on x or y
  }
}

TEST(UpdateConnectivity, SweepFindsTheSameEdgesAsAllPairs) {
  SyntheticMapOptions options;
  options.columns = 12;
  options.rows = 1;
  TopoMap map = make_synthetic_map(options);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> place(0.0, 40.0);
  for (MapPolytope& p : map.polytopes) {  // scatter them so that some overlap deeply, some barely, most not
    const Eigen::Vector3d shift(place(random), place(random) * 0.5, place(random) * 0.05);
    p.b_world += p.A_world * shift;
    p.aabb_min += shift;
    p.aabb_max += shift;
  }
  update_connectivity(map, 0.05);
  std::set<std::pair<PolytopeId, PolytopeId>> expected;
  DeepestPointLp lp;
  for (const MapPolytope& p : map.polytopes)
    for (const MapPolytope& q : map.polytopes)
      if (p.id < q.id && overlap(p, q, lp).depth > 0.05) expected.insert({p.id, q.id});
  std::set<std::pair<PolytopeId, PolytopeId>> found;
  for (const OverlapEdge& edge : map.edges) found.insert({edge.i, edge.j});
  EXPECT_EQ(found, expected);
  EXPECT_GT(expected.size(), 3u);
}

TEST(UpdateConnectivity, RejectsNegativeDepth) {
  TopoMap map;
  EXPECT_THROW(update_connectivity(map, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace topomap::mapping
