// The one deepest-point LP (polytope/deepest_point.hpp) against a brute-force reference: the optimum of
// max s s.t. a_k.x + s <= b_k lies at a vertex of the (x, s) region, where four rows are tight, so
// enumerating every 4-subset of rows, solving it and keeping the best feasible one gives the exact answer.
#include "polytope/deepest_point.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "polytope/box.hpp"
#include "tests/support/random_vector.hpp"

namespace topomap::polytope {
namespace {

constexpr double kFeasible = 1e-9;  // metres: how far a brute-force vertex may violate a row

/// max s over all vertices of the (x, s) region; -inf when none is feasible.
double brute_force_depth(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b) {
  const int m = static_cast<int>(A.rows());
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      for (int k = j + 1; k < m; ++k)
        for (int l = k + 1; l < m; ++l) {
          Eigen::Matrix4d M;
          Eigen::Vector4d h;
          int r = 0;
          for (int row : {i, j, k, l}) {
            M.row(r) << A(row, 0), A(row, 1), A(row, 2), 1.0;
            h(r++) = b(row);
          }
          const Eigen::FullPivLU<Eigen::Matrix4d> lu(M);
          if (!lu.isInvertible()) continue;
          const Eigen::Vector4d z = lu.solve(h);
          if (((A * z.head<3>()).array() + z(3) - b.array()).maxCoeff() > kFeasible) continue;
          best = std::max(best, z(3));
        }
  return best;
}

/// A random bounded polytope: `planes` random halfspaces around `centre` plus a 20 m box.
void random_polytope(std::mt19937& rng, int planes, const Eigen::Vector3d& centre, Eigen::MatrixX3d& A,
                     Eigen::VectorXd& b) {
  std::normal_distribution<double> g(0.0, 1.0);
  A.resize(planes + 6, 3);
  b.resize(planes + 6);
  for (int k = 0; k < planes; ++k) {
    const Eigen::Vector3d n = topomap::testing::random_vector(g, rng).normalized();
    A.row(k) = n.transpose();
    b(k) = n.dot(centre) + g(rng) * 2.0;  // some offsets negative: the region can be empty
  }
  for (int f = 0; f < 6; ++f) {
    const Plane p = box_plane(Box{}, -centre, f);  // the box around centre, in the input frame
    A.row(planes + f) = p.n.transpose();
    b(planes + f) = p.offset;
  }
}

TEST(DeepestPoint, MatchesBruteForceOnRandomPolytopesIncludingEmptyOnes) {
  std::mt19937 rng(11);
  DeepestPointLp lp;
  int empty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::MatrixX3d A;
    Eigen::VectorXd b;
    random_polytope(rng, 4 + trial % 14, Eigen::Vector3d(0.5, -1.0, 2.0), A, b);
    const DeepestPoint found = lp.solve(A, b);
    ASSERT_TRUE(found.solved) << "trial " << trial;
    const double reference = brute_force_depth(A, b);
    EXPECT_NEAR(found.depth, reference, 1e-9) << "trial " << trial;
    EXPECT_NEAR(-((A * found.point - b).maxCoeff()), found.depth, 1e-9) << "the point has that depth";
    empty += found.depth < 0.0 ? 1 : 0;
  }
  EXPECT_GT(empty, 10) << "the trials include regions without interior (negative depth)";
  EXPECT_LT(empty, 290);
}

TEST(DeepestPoint, EqualPlanesDoNotMakeTheBasisSingular) {
  // A re-oriented face of two facets gives two equal planes. In this polytope (a generate() case with the
  // query a micrometre below the box top), the duplicate of a tight row entered the basis and the solver
  // returned "solved" with a NaN depth.
  const double rows[][4] = {
      {-0.78264974669831899, 0.21133290977830207, 0.58548934681827758, 0.11158982515034951},
      {-0.78264974669831899, 0.21133290977830207, 0.58548934681827758, 0.11158982515034951},
      {-0.99999561419516336, 0.0029399320897963376, -0.00035831514768629137, 0.40767925231661223},
      {-0.99999561419516336, 0.0029399320897963376, -0.00035831514768629137, 0.40767925231661223},
      {-1, 0, 0, 1.2426857307760102},
      {1, 0, 0, 0.059598400466150281},
      {0, -1, 0, 0.93294592103548268},
      {0, 1, 0, 0.91605888405102576},
      {0, 0, -1, 7.8248639311717278},
      {0, 0, 1, 1.000000000139778e-06}};
  Eigen::MatrixX3d A(10, 3);
  Eigen::VectorXd b(10);
  for (int k = 0; k < 10; ++k) A.row(k) << rows[k][0], rows[k][1], rows[k][2], b(k) = rows[k][3];
  DeepestPointLp lp;
  const DeepestPoint found = lp.solve(A, b);
  ASSERT_TRUE(found.solved);
  EXPECT_NEAR(found.depth, brute_force_depth(A, b), 1e-9);
  EXPECT_NEAR(-((A * found.point - b).maxCoeff()), found.depth, 1e-9);

  // Random polytopes with every plane given twice or three times: the same answer as without the copies.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::MatrixX3d A1;
    Eigen::VectorXd b1;
    random_polytope(rng, 4 + trial % 10, Eigen::Vector3d(3.0, -2.0, 1.0), A1, b1);
    const int copies = 2 + trial % 2;
    Eigen::MatrixX3d Ak(A1.rows() * copies, 3);
    Eigen::VectorXd bk(A1.rows() * copies);
    for (Eigen::Index r = 0; r < Ak.rows(); ++r) {
      Ak.row(r) = A1.row(r % A1.rows());  // the copies interleaved with the other rows
      bk(r) = b1(r % A1.rows());
    }
    const DeepestPoint single = lp.solve(A1, b1), repeated = lp.solve(Ak, bk);
    ASSERT_TRUE(single.solved && repeated.solved) << "trial " << trial;
    EXPECT_NEAR(repeated.depth, single.depth, 1e-9) << "trial " << trial;
    EXPECT_TRUE(std::isfinite(repeated.depth) && repeated.point.allFinite()) << "trial " << trial;
  }
}

TEST(DeepestPoint, TwoSetsAreTheirIntersection) {
  std::mt19937 rng(5);
  DeepestPointLp lp;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::MatrixX3d A1, A2;
    Eigen::VectorXd b1, b2;
    random_polytope(rng, 6, Eigen::Vector3d::Zero(), A1, b1);
    random_polytope(rng, 6, Eigen::Vector3d(3.0, 0.0, 0.0), A2, b2);
    Eigen::MatrixX3d A(A1.rows() + A2.rows(), 3);
    Eigen::VectorXd b(b1.size() + b2.size());
    A << A1, A2;
    b << b1, b2;
    const DeepestPoint pair = lp.solve(A1, b1, A2, b2);
    ASSERT_TRUE(pair.solved);
    EXPECT_NEAR(pair.depth, brute_force_depth(A, b), 1e-9) << "trial " << trial;
  }
}

TEST(DeepestPoint, FarFromTheOriginKeepsMetreAccuracy) {
  // The LP shifts to a nearby origin, so 1e6 m offsets cost no more than rounding of the coordinates.
  std::mt19937 rng(7);
  DeepestPointLp lp;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::MatrixX3d A;
    Eigen::VectorXd b;
    random_polytope(rng, 10, Eigen::Vector3d::Zero(), A, b);
    const DeepestPoint near = lp.solve(A, b);
    const Eigen::Vector3d shift(1e6, -2e6, 5e5);
    const DeepestPoint far = lp.solve(A, b + A * shift);
    ASSERT_TRUE(near.solved && far.solved);
    EXPECT_NEAR(far.depth, near.depth, 1e-6) << "trial " << trial;
  }
}

TEST(DeepestPoint, PlanesOverloadAgreesWithTheMatrixForm) {
  Planes planes;
  Eigen::MatrixX3d A(6, 3);
  Eigen::VectorXd b(6);
  for (int f = 0; f < 6; ++f) {
    planes.push_back(
        box_plane(Box{Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(1, 4, 3)}, Eigen::Vector3d::Zero(), f));
    A.row(f) = planes.back().n.transpose();
    b(f) = planes.back().offset;
  }
  DeepestPointLp lp;
  const DeepestPoint from_planes = lp.solve(planes);
  const DeepestPoint from_matrix = lp.solve(A, b);
  EXPECT_DOUBLE_EQ(from_planes.depth, 1.0);
  EXPECT_DOUBLE_EQ(from_matrix.depth, 1.0);
  EXPECT_NEAR(from_planes.point.x(), 0.0, 1e-12);
}

TEST(DeepestPoint, KnownBoxesTheirOverlapAndTheirGap) {
  Eigen::MatrixX3d A(6, 3);
  A << -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1;
  Eigen::VectorXd box(6), shifted(6), apart(6);
  box << 0, 2, 0, 2, 0, 2;       // [0,2]^3
  shifted << -1, 3, 0, 2, 0, 2;  // [1,3] x [0,2] x [0,2]
  apart << -3, 4, 0, 2, 0, 2;    // [3,4] x ...: a gap of 1 m along x
  DeepestPointLp lp;
  const DeepestPoint inside = lp.solve(A, box);
  EXPECT_NEAR(inside.depth, 1.0, 1e-12);
  EXPECT_NEAR((inside.point - Eigen::Vector3d(1, 1, 1)).norm(), 0.0, 1e-12);
  const DeepestPoint overlap = lp.solve(A, box, A, shifted);
  EXPECT_NEAR(overlap.depth, 0.5, 1e-12);
  EXPECT_NEAR(overlap.point.x(), 1.5, 1e-12);
  EXPECT_NEAR(lp.solve(A, box, A, apart).depth, -0.5, 1e-12);
}

TEST(DeepestPoint, UnboundedIsNotSolved) {
  Eigen::MatrixX3d A(4, 3);
  A << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1;  // nothing bounds -x, -y, -z
  DeepestPointLp lp;
  EXPECT_FALSE(lp.solve(A, Eigen::VectorXd::Ones(4)).solved);
}

TEST(DeepestPoint, FewerThanFourRowsIsNotSolved) {
  DeepestPointLp lp;
  Eigen::MatrixX3d A(3, 3);
  A.setIdentity();
  EXPECT_FALSE(lp.solve(A, Eigen::VectorXd::Ones(3)).solved);
}

}  // namespace
}  // namespace topomap::polytope
