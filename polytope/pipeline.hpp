#pragma once
/// \file
/// The stages of generate() with their reusable buffers (one generator per thread).

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "polytope/convex_hull.hpp"
#include "polytope/plane.hpp"
#include "polytope/polytope.hpp"
#include "polytope/redundancy.hpp"

namespace topomap::polytope {

/// Dense clouds: in large mode, above this many points in the box, the star polytope is built from the
/// nearest point in each direction cell (a cube map of kDenseCells x kDenseCells cells per face, 2.8 degrees
/// at a face's centre) instead of from every point. The hull of the flipped points costs far more per point
/// than any other stage, and where many points are near the query most of them are its vertices (a confined
/// scan, a sampled sphere, 1.8 million of a 5-million-point room), so no filter that keeps every vertex could
/// make it cheap. The guarantee does not rest on the star polytope: the verification checks every point of
/// the box against the final planes and the repair cuts off any that is inside (docs/algorithm.md, "Dense
/// clouds"). 32768 is about 5 points per cell: measured below it (KITTI box-A crops, 22-28k points) the
/// cells lose 4 % of the volume; above it (the crops with the ground, about 70k; confined scans of 58k)
/// they give as much or more in a half to a quarter of the time. Options::star_cells asks for the cells
/// on any cloud.
constexpr std::size_t kDenseCloudPoints = 32768;
constexpr int kDenseCells = 32;
/// Paper mode, the fast one, takes the cells from fewer points: whenever they keep at most kPaperCellsKept
/// of the points in the box, tried from kPaperCellsFrom points. Measured on KITTI box-A crops and on the
/// same crops thinned to a half, a third and a quarter (5,500-27,500 points): 0.3-0.6 times the time of
/// every point, for 96-100 % of the volume (docs/benchmarks.md, "Issue 16, round 4"). Large mode keeps every
/// point up to kDenseCloudPoints: its rounds start from the paper polytope, and the room lost 1 m^3 of its
/// 382.5 from the cells' start. A sparse cloud spread over every direction (3,600 points in 6,144 cells)
/// keeps nearly every point in the cells and gains nothing: every point is flipped there.
constexpr std::size_t kPaperCellsFrom = 4096;
constexpr double kPaperCellsKept = 0.5;

class PolytopeGenerator {
 public:
  Polytope run(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& query,
               const Options& options);

 private:
  /// Drops non-finite points, crops to the box, moves to the query frame, appends box virtual points.
  void crop(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& query, const Options& options,
            Polytope& out);
  /// Sphere flip, hull of the flipped points, star-convex polytope (out.star_*).
  void star_polytope(const Options& options, Polytope& out);
  /// One redundancy removal (reduced_, its planes matched to the box faces they coincide with).
  void reduce(Planes& planes, Polytope& out);
  /// reduce() and verify_reduced().
  void reduce_and_verify(Planes& planes, const Options& options, Polytope& out,
                         std::size_t max_violators = std::numeric_limits<std::size_t>::max());
  /// Redundancy removal, verification against the points and repair, until nothing is inside.
  Planes reduce_verify_repair(Planes planes, const Options& options, Polytope& out);
  /// The repair of violators_ and the redundancy removal and verification after it, until nothing is inside
  /// (reduced_ and violators_ hold a reduction and its verification); returns the kept planes.
  Planes repair_until_free(const Options& options, Polytope& out);
  /// Options::relax: the kept planes (reduced_'s) moved back out where other planes keep their points out,
  /// then reduced and verified again; `kept` itself, reduced_ unchanged, when none moves.
  Planes relax(Planes kept, const Eigen::Vector3d& query, const Options& options, Polytope& out);
  /// The relaxation's starting planes (`kept` and the box faces); fills relax_points_ for its first round.
  Planes relax_start(const Planes& kept, const Eigen::Vector3d& query, const Options& options,
                     const Polytope& out);
  /// One relaxation of `start` against relax_points_, reduced into reduced_ (not verified); returns the
  /// planes moved, 0 (reduced_ unchanged) when none moved.
  int relax_round(const Planes& start, const Options& options, Polytope& out);
  /// Options::turn and Options::split: reduced_'s planes turned (turn.hpp), then split (split.hpp), each
  /// change kept when it grows the polytope, moved out again and reduced into reduced_ (not verified); sets
  /// turned_ and split_ (both 0: reduced_ unchanged).
  void turn_round(const Planes& start, const Options& options, Polytope& out);
  /// The verification of every point against reduced_'s planes (violators_, the first `max_violators`);
  /// points beyond reduced_'s farthest vertex are outside without a test.
  void verify_reduced(const Options& options,
                      std::size_t max_violators = std::numeric_limits<std::size_t>::max());
  /// Large mode with Options::relax: enlarge() from the convexified polytope (reduced_), and the relaxed
  /// one when that is larger; fills the relax and enlarge timings.
  Planes relax_and_enlarge(Planes kept, const Eigen::Vector3d& query, const Options& options, Polytope& out);
  /// Adds the violators not yet among relax_points_ and more than `shallow` (metres) inside to them; false
  /// when there is none.
  bool add_new_relax_points(double shallow);
  /// Large mode: from the paper result as convexified (in reduced_), separating planes around inscribed
  /// ellipsoids; keeps the largest verified polytope, never smaller than the paper result, nor than
  /// `relaxed` (the paper result relaxed, verified) when given.
  Planes enlarge(const Eigen::Vector3d& query, const Options& options, Polytope& out,
                 const ReducedPolytope* relaxed = nullptr);
  /// Fills A, b, vertices, faces, volume and depths in the input frame from `planes` and reduced_.
  void finish(const Planes& planes, const Eigen::Vector3d& query, Polytope& out);

  std::vector<Eigen::Vector3d> local_;     ///< cropped points then box points, query frame
  std::vector<PointRef> refs_;             ///< what each entry of local_ is
  std::size_t n_real_ = 0;                 ///< local_[0, n_real_) are input points
  double farthest_ = 0.0;                  ///< largest |local_| (box points included), metres
  std::vector<int> cell_nearest_;          ///< dense clouds: per direction cell, its nearest point
  std::vector<int> hull_input_;            ///< dense clouds: the indices into local_ that are flipped
  std::vector<Eigen::Vector3d> selected_;  ///< dense clouds: local_ at hull_input_
  std::vector<int> star_points_;           ///< the star polytope's input vertices, indices into local_
  std::vector<int> relax_points_;          ///< the input points relax() moves planes to
  int turned_ = 0;                         ///< planes turned in the last relax_round
  int split_ = 0;                          ///< planes split in the last relax_round
  std::vector<char> relax_in_;             ///< per input point, whether it is in relax_points_
  std::vector<Eigen::Vector3d> flipped_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> star_index_;
  std::vector<Eigen::Vector3d> star_local_;
  ReducedPolytope reduced_;  ///< the last redundancy removal's (or the best enlargement's), query frame
  std::vector<int> violators_;
  ConvexHull3 hull_;
  ConvexHull3 aux_hull_;
};

}  // namespace topomap::polytope
