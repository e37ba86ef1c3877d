// The Chebyshev centre LP against closed forms and against its own optimality condition.
#include <gtest/gtest.h>

#include <random>

#include "polytope/box.hpp"
#include "polytope/chebyshev.hpp"
#include "tests/support/random_vector.hpp"

namespace topomap::polytope {
namespace {

TEST(Chebyshev, BoxCentreAndHalfTheShortestSide) {
  Box box;
  box.min = Eigen::Vector3d(-1.0, -4.0, 0.0);
  box.max = Eigen::Vector3d(5.0, 4.0, 3.0);
  Planes planes;
  for (int f = 0; f < 6; ++f) planes.push_back(box_plane(box, Eigen::Vector3d::Zero(), f));
  const ChebyshevBall ball = chebyshev_ball(planes);
  ASSERT_TRUE(ball.solved);
  EXPECT_NEAR(ball.radius, 1.5, 1e-12);
  EXPECT_NEAR(ball.centre.z(), 1.5, 1e-12);
}

TEST(Chebyshev, RegularTetrahedronInradius) {
  // Faces at distance 1 from the origin along the four tetrahedron directions: the inradius is 1.
  Planes planes;
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1),
                                   Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(-1, -1, 1)}) {
    Plane p;
    p.n = d.normalized();
    p.offset = 1.0 + p.n.dot(Eigen::Vector3d(0.3, -0.2, 0.1));
    planes.push_back(p);
  }
  const ChebyshevBall ball = chebyshev_ball(planes);
  ASSERT_TRUE(ball.solved);
  EXPECT_NEAR(ball.radius, 1.0, 1e-12);
  EXPECT_NEAR((ball.centre - Eigen::Vector3d(0.3, -0.2, 0.1)).norm(), 0.0, 1e-12);
}

TEST(Chebyshev, NoRandomPerturbationOfTheCentreDoesBetter) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Planes planes;
    for (int i = 0; i < 8 + trial % 60; ++i) {
      Plane p;
      p.n = topomap::testing::random_vector(g, rng).normalized();
      p.offset = 0.5 + std::abs(g(rng));
      planes.push_back(p);
    }
    for (int f = 0; f < 6; ++f) planes.push_back(box_plane(Box{}, Eigen::Vector3d::Zero(), f));
    const ChebyshevBall ball = chebyshev_ball(planes);
    ASSERT_TRUE(ball.solved) << "trial " << trial;
    auto depth = [&](const Eigen::Vector3d& x) {
      double d = 1e300;
      for (const Plane& p : planes) d = std::min(d, p.offset - p.n.dot(x));
      return d;
    };
    EXPECT_NEAR(depth(ball.centre), ball.radius, 1e-12);
    EXPECT_GE(ball.radius, depth(Eigen::Vector3d::Zero()) - 1e-12);
    for (int k = 0; k < 50; ++k)
      EXPECT_LE(depth(ball.centre + 1e-3 * topomap::testing::random_vector(g, rng)), ball.radius + 1e-12);
  }
}

}  // namespace
}  // namespace topomap::polytope
