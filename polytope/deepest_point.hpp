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
  static constexpr double kTolerance = 1e-12;  ///< on multipliers and on unit-length directions
  void append(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b);
  DeepestPoint run();
  /// One simplex run on the rows shifted to x_ref (the answer is moved back by it).
  DeepestPoint run_once(const Eigen::Vector3d& x_ref);
  /// Moves from the top of the feasible region above x_ref to a vertex (four tight rows).
  bool crash(Eigen::Vector4d& z, int basis[4]);
  /// Nearest row j not in basis[0..m) that z + t d hits (t >= 0); -1 when none.
  int ratio_test(const Eigen::Vector4d& z, const Eigen::Vector4d& d, const int* basis, int m,
                 double& t) const;

  /// Leaves one row of each group of near copies (kNearCopy), the tightest.
  void drop_near_copies();
  /// Every row holds at z (within kFeasibleSlack_m): the check of an optimal vertex.
  bool feasible(const Eigen::Vector4d& z) const;
  bool harris_ = false;  ///< the ratio test: Bland's smallest index, or Harris' steepest within a slack
  std::vector<Eigen::Vector4d> rows_;  ///< (a_k, 1)
  std::vector<double> rhs_;            ///< b_k - a_k.x_ref
  std::vector<std::size_t> order_;     ///< scratch of drop_near_copies
  std::vector<char> keep_;
};

}  // namespace topomap::polytope
