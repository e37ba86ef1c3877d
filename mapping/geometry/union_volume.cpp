#include "mapping/geometry/union_volume.hpp"

#include <stdexcept>
#include <string>

#include "mapping/geometry/map_geometry_mesh.hpp"
#include "polytope/deepest_point.hpp"

namespace topomap::mapping {
namespace {

/// A convex piece {x : A x <= b}, world frame, unit normals.
struct Piece {
  Eigen::MatrixX3d A;
  Eigen::VectorXd b;
};

Piece with_row(const Piece& piece, const Eigen::Vector3d& normal, double offset) {
  Piece out{Eigen::MatrixX3d(piece.A.rows() + 1, 3), Eigen::VectorXd(piece.b.size() + 1)};
  out.A << piece.A, normal.transpose();
  out.b << piece.b, offset;
  return out;
}

bool boxes_meet(const MapPolytope& p, const MapPolytope& q) {
  return (p.aabb_min.array() <= q.aabb_max.array()).all() && (q.aabb_min.array() <= p.aabb_max.array()).all();
}

/// Subtracts the convex `minus` from every piece: the pieces of the difference, disjoint.
std::vector<Piece> subtract(const std::vector<Piece>& pieces, const MapPolytope& minus,
                            polytope::DeepestPointLp& lp) {
  std::vector<Piece> out;
  for (const Piece& piece : pieces) {
    const polytope::DeepestPoint meet = lp.solve(piece.A, piece.b, minus.A_world, minus.b_world);
    if (!meet.solved || meet.depth < kUnionPieceDepth) {
      out.push_back(piece);  // minus does not reach into this piece
      continue;
    }
    Piece inside = piece;  // piece n h_1 n ... n h_{k-1}
    for (Eigen::Index k = 0; k < minus.A_world.rows(); ++k) {
      const Eigen::Vector3d n = minus.A_world.row(k).transpose();
      Piece outside = with_row(inside, -n, -minus.b_world(k));
      const polytope::DeepestPoint deep = lp.solve(outside.A, outside.b);
      // When nothing of `inside` lies beyond h_k, h_k does not cut it: adding the row would only make
      // every later piece larger to mesh.
      if (!deep.solved || deep.depth < kUnionPieceDepth) continue;
      out.push_back(std::move(outside));
      inside = with_row(inside, n, minus.b_world(k));
    }
  }
  return out;
}

}  // namespace

UnionVolume union_volume(const std::vector<MapPolytope>& polytopes) {
  UnionVolume result;
  polytope::DeepestPointLp lp;
  for (std::size_t i = 0; i < polytopes.size(); ++i) {
    const MapPolytope& p = polytopes[i];
    result.sum_m3 += p.volume_m3;
    std::vector<Piece> pieces{Piece{p.A_world, p.b_world}};
    bool overlapped = false;
    for (std::size_t j = 0; j < i; ++j) {
      if (!boxes_meet(p, polytopes[j])) continue;
      const polytope::DeepestPoint meet =
          lp.solve(p.A_world, p.b_world, polytopes[j].A_world, polytopes[j].b_world);
      if (!meet.solved || meet.depth < kUnionPieceDepth) continue;
      ++result.overlapping_pairs;
      overlapped = true;
      if (!pieces.empty()) pieces = subtract(pieces, polytopes[j], lp);
    }
    if (!overlapped) {
      result.volume_m3 += p.volume_m3;
      continue;
    }
    for (const Piece& piece : pieces) {
      const HalfspaceMesh mesh = mesh_of_halfspaces(piece.A, piece.b);
      if (!mesh.ok) {
        throw std::runtime_error("union volume: a piece of polytope " + std::to_string(p.id) +
                                 " could not be measured: " + mesh.problem);
      }
      result.volume_m3 += mesh.volume;
      ++result.pieces;
    }
  }
  return result;
}

}  // namespace topomap::mapping
