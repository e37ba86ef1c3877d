// The one deepest-point LP (polytope/deepest_point.hpp) against a brute-force reference: the optimum of
// max s s.t. a_k.x + s <= b_k lies at a vertex of the (x, s) region, where four rows are tight, so
// enumerating every 4-subset of rows, solving it and keeping the best feasible one gives the exact answer.
#include "polytope/deepest_point.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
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

TEST(DeepestPoint, NearlyParallelPlanesGiveAFeasiblePoint) {
  // A generate() case (random halfspace cloud, the query a micrometre inside the box's +x face): the box's
  // -x face and a facet plane 2.2e-4 rad from it were both tight, and the null-space projector computed
  // through an explicit inverse moved the point off the null space; the vertex of the final basis lay
  // 11 m outside the box's +y face, with the right depth.
  const double rows[][4] = {
      {0, 0.65752598532852558, 0.75343186726986244, 2.4513086977767822},
      {0, -0.5246982975140716, -0.85128825704683309, 3.3570711229694892},
      {0.73986145845910833, -0.67096621342268281, -0.04908525982398497, 2.1291781546149871},
      {-0.26959373726298735, 0.243791338590504, 0.93160345644315079, 2.3997827670944933},
      {-0.6894087204173649, -0.72437256726942079, 0, 3.0362443505686043},
      {-0.99999997626875459, 0, 0.00021785887677264469, 1.2299346948666805},
      {0, -0.5246982975140716, -0.85128825704683309, 3.3570711229694892},
      {-0.91862269055389689, 0.2082031057488829, 0.33583302273010451, 1.9271324729543615},
      {-0.99786532156888041, -0.031251190539269551, 0.05734250692211685, 1.3341317012442528},
      {0.97213194842591011, -0.23443437215912613, 0, 0.7082335970067819},
      {-0.65654447702223784, -0.52815503097897443, 0.53851797829152814, 2.9504986490724958},
      {-0.74539866157389878, -0.57137555755857583, 0.34338143157204465, 2.7175053509084939},
      {-0.49263685836828514, -0.86243528207288189, 0.11625106456671627, 3.2365866600857331},
      {0.62394563391492308, 0.07682674186864677, 0.77768213149869481, 0.79722819209418261},
      {0.68958207506240476, 0.024984384759525111, 0.72377644495439053, 0.71275003904358791},
      {0.46589840047638426, 0.51095219016951532, 0.72240330826659582, 1.9346205748677738},
      {-0.26067743173697727, 0.55908373518289622, 0.78706585088984449, 2.4367285916728219},
      {0.24810420607186248, 0.22468040482599186, 0.94231789679315714, 1.3480433985846545},
      {-0.0090055153693092294, 0.65049638914116392, 0.75945595554136036, 2.4392365803680875},
      {0.38528337812198138, 0.52749365523046865, 0.75717049746705922, 2.0258845717486111},
      {-1, 0, 0, 1.2298873890124007},
      {1, 0, 0, 9.9999999925159955e-07},
      {0, -1, 0, 6.2710976965348522},
      {0, 1, 0, 3.4791136655219788},
      {0, 0, -1, 2.0814844530156336},
      {0, 0, 1, 4.8147905128516388},
  };
  const int count = static_cast<int>(sizeof(rows) / sizeof(rows[0]));
  Eigen::MatrixX3d A(count, 3);
  Eigen::VectorXd b(count);
  for (int k = 0; k < count; ++k) A.row(k) << rows[k][0], rows[k][1], rows[k][2], b(k) = rows[k][3];
  DeepestPointLp lp;
  const DeepestPoint found = lp.solve(A, b);
  ASSERT_TRUE(found.solved);
  EXPECT_NEAR(found.depth, brute_force_depth(A, b), 1e-9);
  EXPECT_NEAR(-((A * found.point - b).maxCoeff()), found.depth, 1e-9) << "the point is inside, that deep";

  // Random polytopes where each plane has a twin turned by 1e-6 to 1e-3 rad about a random axis.
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    Eigen::MatrixX3d A1;
    Eigen::VectorXd b1;
    random_polytope(rng, 4 + trial % 6, Eigen::Vector3d(-1.0, 0.5, 2.0), A1, b1);
    const double angle = std::pow(10.0, -6.0 + 3.0 * (trial % 4) / 3.0);
    Eigen::MatrixX3d A2(2 * A1.rows(), 3);
    Eigen::VectorXd b2(2 * A1.rows());
    for (Eigen::Index r = 0; r < A1.rows(); ++r) {
      const Eigen::Vector3d axis = topomap::testing::random_vector(g, rng).normalized();
      const Eigen::Vector3d n = A1.row(r).transpose();
      A2.row(2 * r) = n.transpose();
      A2.row(2 * r + 1) = (Eigen::AngleAxisd(angle, axis) * n).transpose();
      b2(2 * r) = b1(r);
      b2(2 * r + 1) = b1(r) + 1e-5 * g(rng);
    }
    const DeepestPoint twin = lp.solve(A2, b2);
    ASSERT_TRUE(twin.solved) << "trial " << trial;
    EXPECT_NEAR(twin.depth, brute_force_depth(A2, b2), 1e-9) << "trial " << trial;
    EXPECT_NEAR(-((A2 * twin.point - b2).maxCoeff()), twin.depth, 1e-9) << "trial " << trial;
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
