#include "polytope/chebyshev.hpp"

#include "polytope/deepest_point.hpp"

namespace topomap::polytope {

ChebyshevBall chebyshev_ball(const Planes& planes) {
  thread_local DeepestPointLp lp;  // keeps its buffers between calls
  const DeepestPoint deepest = lp.solve(planes);
  ChebyshevBall ball;
  ball.solved = deepest.solved;
  if (!deepest.solved) return ball;
  ball.centre = deepest.point;
  ball.radius = deepest.depth;
  return ball;
}

}  // namespace topomap::polytope
