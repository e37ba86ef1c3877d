#pragma once
/// \file
/// Large convex point-free polytopes around a query point, directly on a point cloud
/// (sphere flipping, star-convex polytope, convexification; see docs/algorithm.md).
/// Everything is in the frame of the input points, metres; this header depends on Eigen only.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace topomap::polytope {

/// Axis-aligned box in the input frame, metres. Bounds the polytope in every direction.
struct Box {
  Eigen::Vector3d min{-10.0, -10.0, -10.0};
  Eigen::Vector3d max{10.0, 10.0, 10.0};
};

/// paper: the paper's method plus verify-and-repair. large: paper, then enlarged (docs/algorithm.md).
enum class Mode { paper, large };

/// Which convex hull runs on the flipped points (the other hulls always use the own quickhull).
enum class HullBackend { quickhull, qhull };

/// "paper", "large"; "quickhull", "qhull": the names the command line and the configuration use.
std::string to_string(Mode mode);
std::string to_string(HullBackend hull);
/// The mode or hull of that name; std::invalid_argument listing the names otherwise ("must be paper or
/// large; found 'x'"). Parsed once where text comes in; the pipeline compares enums.
Mode mode_from_string(const std::string& name);
HullBackend hull_from_string(const std::string& name);

/// Valid ranges of the numeric options, checked by validate_options before anything is computed
/// (docs/algorithm.md, "Options and their ranges"). Beyond them the arithmetic stops meaning anything: a
/// flip radius of 1e200 m puts every flipped point at the same rounded distance, and qhull crashed on it.
namespace limits {
constexpr double max_coordinate_m = 1e7;   ///< |box bound| and |query coordinate|, metres
constexpr double max_radius_factor = 1e3;  ///< radius_factor in (0.5, this]
constexpr double max_radius_m = 1e9;       ///< explicit radius in [0, this] (0: use radius_factor)
constexpr double max_margin_m = 1e6;       ///< margin in [0, this]
constexpr double min_clearance_m = 1e-12;  ///< min_clearance in [this, max_clearance_m]
constexpr double max_clearance_m = 1e3;
constexpr double min_tolerance_m = 1e-15;  ///< hull_tolerance in [this, max_tolerance_m]
constexpr double max_tolerance_m = 1e-3;   ///< hull_tolerance and verify_tolerance (which may be 0)
constexpr int max_box_face_samples = 64;   ///< box_face_samples in [0, this]: 6 (64+2)^2 box points
constexpr int max_large_iterations = 100;  ///< large_iterations in [0, this]
constexpr int max_star_cells = 256;        ///< star_cells in [0, this]: at most 6 * 256^2 flipped points
}  // namespace limits

struct Options {
  Box box;                         ///< crop and bound, input frame
  double radius = 0.0;             ///< sphere-flip radius R, metres; 0: radius_factor * largest distance
  double radius_factor = 1.5;      ///< used when radius <= 0; must exceed 0.5
  double margin = 0.0;             ///< every plane is at least this far from the query, metres
  double min_clearance = 1e-6;     ///< a point closer than max(margin, this) to the query is an error
  double hull_tolerance = 1e-9;    ///< absolute distance (m) under which a point counts as on a hull facet
  double verify_tolerance = 1e-9;  ///< point p is outside when some plane has a.p >= b - this
  int box_face_samples = 2;        ///< virtual points per box edge between the corners (grid on each face)
  /// The star polytope from the nearest point in each direction cell, star_cells x star_cells cells per face
  /// of a cube map about the query, instead of from every point in the box: the hull then costs the cells,
  /// not the points (a KITTI crop of 25,000 points: 32 gives 0.45 ms instead of 0.9 and 96 % of the
  /// volume). The guarantee is unchanged: every point is verified against the final planes and any found
  /// inside is cut off (docs/algorithm.md, "Dense clouds"). 0: chosen by mode (Counts::star_cells says
  /// which was used): paper mode takes 32 cells from kPaperCellsFrom (4,096) points in the box whenever
  /// they keep at most half of the points (a lidar scan; not a sparse cloud spread over every direction);
  /// large mode takes 32 above kDenseCloudPoints (32,768) points, and every point below.
  int star_cells = 0;
  /// After the convexification, each plane is moved back out as far as the nearest point no other plane
  /// keeps out (docs/algorithm.md, step 7b "Relaxation"); every point is verified after it. Paper mode: the
  /// room 158 -> 256 m^3, the KITTI box-A crops 368 -> 452 in 0.42 ms instead of 0.35 (docs/benchmarks.md,
  /// issue 16 round 5). Large mode starts its rounds from the polytope as convexified and keeps the relaxed
  /// one when that is larger, so that it never ends below paper mode's result. false: the paper's planes.
  bool relax = true;
  /// With relax: in each round of the relaxation, each plane is also turned to face the points it alone keeps
  /// out (the plane through the point of their hull nearest the query), a turn kept when it grows the
  /// polytope (docs/algorithm.md, step 7c "Turning"). Unlike the moves, a turn cuts part of the polytope
  /// before it, so the result need not contain the unrelaxed one. Skipped above 32 planes (its cost grows as
  /// the planes squared). The room 256 -> 292 m^3, the cross 463 -> 494 (docs/benchmarks.md, round 6).
  bool turn = true;
  /// With relax: in each round of the relaxation, after the turns, each plane is also replaced by the planes
  /// tangent to the polytope's inertia ellipsoid that keep out the points it alone keeps out, when that
  /// grows the polytope (docs/algorithm.md, step 7d "Splitting"). Like a turn, a split can cut part of the
  /// polytope before it. Skipped above 32 planes, as the turning. The KITTI box-A crops 453 -> 497 m^3 in
  /// 0.53 ms instead of 0.46, the room 292 -> 313 (docs/benchmarks.md, round 7).
  bool split = true;
  Mode mode = Mode::paper;
  int large_iterations = 5;  ///< large mode: ellipsoid-and-planes rounds
  HullBackend hull = HullBackend::quickhull;
};

/// A point that defines geometry: an input point (index into the input array) or a box virtual point
/// (index into Polytope::box_points).
struct PointRef {
  enum class Kind : std::uint8_t { input, box };
  Kind kind = Kind::input;
  std::uint32_t index = 0;
};

/// How a plane can be rebuilt from points, so that it follows the points when their poses change.
struct PlaneSource {
  enum class Kind : std::uint8_t {
    box,    ///< face `box_face` of the box (0..5 = -x,+x,-y,+y,-z,+z)
    facet,  ///< normal of triangle normal_refs (oriented away from the query), through offset_ref
    axis,   ///< normal along box face `box_face`'s outward axis, through offset_ref
    ray,    ///< normal along offset_ref - query, through offset_ref
    fixed,  ///< normal `fixed_normal` (large mode: an ellipsoid; paper mode: a re-oriented facet), through
            ///< offset_ref
  };
  Kind kind = Kind::box;
  int box_face = 0;
  std::array<PointRef, 3> normal_refs{};
  PointRef offset_ref{};
  bool offset_at_margin = false;  ///< offset is normal.query + margin instead of through offset_ref
  Eigen::Vector3d fixed_normal = Eigen::Vector3d::Zero();  ///< for Kind::fixed, input frame, unit
};

/// Wall-clock time of each stage of generate(), milliseconds; `topomap polytope --json` prints them as
/// `stage_ms` under the names without `_ms`.
struct Timings {
  double crop_ms = 0;  ///< finite points in the box, moved to the query frame; box virtual points
  double flip_ms = 0;  ///< dense clouds' nearest point per direction cell, then the sphere flip
  double hull_ms = 0;  ///< hull of the flipped points, star polytope
  double convexify_ms = 0;
  double reduce_verify_repair_ms = 0;  ///< redundancy removal, verification against every point, repair
  double relax_ms = 0;    ///< planes moved back out, then their redundancy removal, verification and repair
  double enlarge_ms = 0;  ///< large mode only
  double finish_ms = 0;   ///< A, b, vertices, faces, volume, Chebyshev ball in the input frame
  double total_ms = 0;
};

struct Counts {
  std::size_t input_points = 0;
  std::size_t dropped_nonfinite = 0;  ///< NaN or Inf coordinate, ignored
  std::size_t outside_box = 0;        ///< cropped away (they cannot be inside: the box bounds the result)
  std::size_t flipped_points = 0;     ///< points in the box (or their cells' nearest) plus box virtual points
  int star_cells = 0;  ///< cells per cube-face edge the star polytope was built from; 0: from every point
  std::size_t star_vertices = 0;
  std::size_t repaired_violations = 0;  ///< points found strictly inside before repair
  std::size_t repair_planes = 0;        ///< planes added by the repair
  std::size_t relaxed_planes = 0;       ///< planes moved back out or dropped by the relaxation
  std::size_t turned_planes = 0;        ///< planes turned or dropped by the turning (Options::turn)
  std::size_t split_planes = 0;         ///< planes replaced by tangent planes (Options::split)
  std::size_t relax_rounds = 0;         ///< relaxations verified (each after the last let points inside)
  std::size_t redundancy_passes = 0;
  std::size_t qhull_hulls =
      0;  ///< hulls recomputed by qhull: the quickhull's failed its check (near-coplanar)
};

/// The result: the convex polytope {x : A x <= b} (rows of A are unit normals) and how it was made.
struct Polytope {
  Eigen::MatrixX3d A;
  Eigen::VectorXd b;
  std::vector<PlaneSource> plane_sources;  ///< one per row of A
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;  ///< per row of A: vertex indices, counter-clockwise seen from outside

  std::vector<PointRef> star_vertices;             ///< the point-free star-convex polytope's vertices
  std::vector<std::array<int, 3>> star_triangles;  ///< indices into star_vertices, outward
  std::vector<Eigen::Vector3d> box_points;         ///< the box virtual points, input frame

  Eigen::Vector3d query = Eigen::Vector3d::Zero();
  Eigen::Vector3d interior_point = Eigen::Vector3d::Zero();  ///< Chebyshev centre
  double interior_depth = 0.0;  ///< radius of the largest ball centred at interior_point, metres
  double query_depth = 0.0;     ///< distance from the query to the nearest plane, metres
  double volume_m3 = 0.0;
  double radius = 0.0;  ///< sphere-flip radius used, metres

  Timings timings;
  Counts counts;

  /// True when a.x <= b + tolerance for every plane.
  bool contains(const Eigen::Vector3d& x, double tolerance = 0.0) const;
  /// How many finite points are strictly inside: a.x < b - tolerance (metres) for every plane. Independent
  /// of generate()'s verification; about one plane test per point outside (the plane that last had a point
  /// in the same direction from interior_point on or beyond it is tried first), every plane for a point
  /// inside.
  std::size_t count_strictly_inside(const std::vector<Eigen::Vector3d>& points, double tolerance) const;
  double volume() const { return volume_m3; }
  std::size_t plane_count() const { return static_cast<std::size_t>(b.size()); }
  /// Position of a point reference: the input array or box_points.
  Eigen::Vector3d position(const PointRef& ref, const std::vector<Eigen::Vector3d>& input) const;
};

/// Throws std::invalid_argument naming the first option outside its range (limits), with its value, the
/// range and the unit: NaN and Inf are refused everywhere; an empty box; an unknown mode or hull.
void validate_options(const Options& options);

/// Builds the polytope around `query` (input frame). Throws std::invalid_argument when an option is out of
/// range (validate_options), the query is not finite or outside the box shrunk by the margin, or closer than
/// max(margin, min_clearance) to a finite point (the message gives the distance and the point's index). An
/// empty cloud gives the box.
Polytope generate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& query,
                  const Options& options = {});

}  // namespace topomap::polytope
