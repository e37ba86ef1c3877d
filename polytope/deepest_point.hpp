#pragma once
/// \file
/// The deepest point of an intersection of halfspaces: max s s.t. a_k.x + s <= b_k (unit normals a_k),
/// an LP in the four variables (x, s), solved exactly by an active-set simplex with Bland's rule. The one
/// solver of this problem in topomap: a polytope's Chebyshev ball (polytope/chebyshev.hpp), a map
/// polytope's interior point and the overlap of two polytopes (mapping/geometry/connectivity) all use it.

#include <Eigen/Core>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// Centre and radius of the largest ball inside every halfspace (a Chebyshev ball).
struct DeepestPoint {
  bool solved = false;  ///< false: unbounded or the iteration limit was hit (the halfspaces do not bound)
  double depth = 0.0;   ///< metres; negative when the halfspaces have no common interior
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< same frame as the halfspaces
};

/// Reusable solver: keeps its buffers between calls (one per thread). The halfspaces must bound a
/// region (their normals positively span R^3), which holds for any bounded polytope.
class DeepestPointLp {
 public:
  /// Deepest point of {x : A x <= b}.
  DeepestPoint solve(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b);
  /// Deepest point of {x : n_k.x <= offset_k}.
  DeepestPoint solve(const Planes& planes);
  /// Deepest point of {x : A1 x <= b1, A2 x <= b2}.
  DeepestPoint solve(const Eigen::MatrixX3d& A1, const Eigen::VectorXd& b1, const Eigen::MatrixX3d& A2,
                     const Eigen::VectorXd& b2);

 private:
  void append(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b);
  DeepestPoint run();
  /// Moves from the top of the feasible region above x_ref to a vertex (four tight rows).
  bool crash(Eigen::Vector4d& z, int basis[4]);
  /// Nearest row j not in basis[0..m) that z + t d hits (t >= 0); -1 when none.
  int ratio_test(const Eigen::Vector4d& z, const Eigen::Vector4d& d, const int* basis, int m,
                 double& t) const;

  /// Every row holds at z (within kFeasibleSlack_m): the check of an optimal vertex.
  bool feasible(const Eigen::Vector4d& z) const;
  std::vector<Eigen::Vector4d> rows_;  ///< (a_k, 1)
  std::vector<double> rhs_;            ///< b_k - a_k.x_ref
};

}  // namespace topomap::polytope
