#include "polytope/convexify_orient.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "polytope/convexify.hpp"
#include "polytope/convexify_cones.hpp"

namespace topomap::polytope::detail {

void coplanar_faces(const ConvexHull3& hull, HullFaces& faces) {
  const std::size_t n_facets = hull.triangles().size();
  faces.face_of.assign(n_facets, -1);
  faces.start.assign(1, 0);
  faces.facets.clear();
  for (std::size_t root = 0; root < n_facets; ++root) {
    if (faces.face_of[root] >= 0) continue;
    const int face = faces.count();
    const Eigen::Vector3d& n = hull.normals()[root];
    const double d = hull.offsets()[root], tolerance_m = kCoplanar * (1.0 + std::abs(d));
    const std::size_t first = faces.facets.size();
    faces.face_of[root] = face;
    faces.facets.push_back(static_cast<int>(root));
    for (std::size_t next = first; next < faces.facets.size(); ++next) {  // breadth first over the face
      for (int g : hull.neighbors()[faces.facets[next]]) {
        if (g < 0 || faces.face_of[g] >= 0) continue;
        if ((hull.normals()[g] - n).norm() > kCoplanar || std::abs(hull.offsets()[g] - d) > tolerance_m)
          continue;
        faces.face_of[g] = face;
        faces.facets.push_back(g);
      }
    }
    std::sort(faces.facets.begin() + static_cast<std::ptrdiff_t>(first), faces.facets.end());
    faces.start.push_back(static_cast<int>(faces.facets.size()));
  }
}

namespace {

/// Components of a unit normal closer than this count as equal when choosing the search's sideways axis.
constexpr double kAxisTie = 1e-6;
/// A tilted plane is kept only when the volume grows by more than this fraction of it plus this many m^3:
/// a gain of rounding size would let the search move on for ever.
constexpr double kMinRelativeGain = 1e-9;
constexpr double kMinGain_m3 = 1e-12;

/// The coordinate axis along which unit normal n has its smallest component (see orient_faces).
int sideways_axis(const Eigen::Vector3d& n) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) < std::abs(n[axis]) - kAxisTie) axis = k;
  return axis;
}

}  // namespace

void orient_faces(const OrientInput& in, const std::vector<PointRef>& star_refs,
                  const std::vector<int>& chosen, Planes& planes) {
  const HullFaces& faces = *in.faces;
  const std::vector<Eigen::Vector3d>& star = *in.star;
  const std::size_t n_facets = in.hull->triangles().size();
  // Every facet's cone cut at its face's paper plane, farthest reaching first: a plane at offset d (its
  // distance from the query) cuts only cones that reach beyond d. Cut at the face's plane, not at the facet's
  // own push: the union of a face's cones cut at one plane is the same solid however the face is
  // triangulated.
  thread_local ConeArrays cones;
  cones.sorted.resize(n_facets);
  for (std::size_t i = 0; i < n_facets; ++i)
    cones.sorted[i] = cone_of(in, static_cast<int>(i), in.face_offset[faces.face_of[i]]);
  cones.assign();
  std::vector<Cone> own, own_cut;
  for (std::size_t ci = 0; ci < chosen.size(); ++ci) {
    const int face = chosen[ci];
    auto offset_of = [&](const Eigen::Vector3d& n, int& binding) {
      double offset = std::numeric_limits<double>::infinity();
      for (int m = in.cone_start[ci]; m < in.cone_start[ci + 1]; ++m) {
        const double depth = n.dot(star[in.cone_members[m]]);
        if (depth < offset) offset = depth, binding = in.cone_members[m];
      }
      return offset;
    };
    // The face's own cones count uncut (their cut is what is being chosen), the others at their planes.
    own.clear(), own_cut.clear();
    for (int k = faces.start[face]; k < faces.start[face + 1]; ++k) {
      own.push_back(cone_of(in, faces.facets[k], in.hull->offsets()[faces.facets[k]]));
      own_cut.push_back(cone_of(in, faces.facets[k], in.face_offset[face]));
    }
    auto kept = [&](const Eigen::Vector3d& n, double offset) {
      double volume = -cones.total_cut(n, offset);
      for (std::size_t g = 0; g < own.size(); ++g)  // own_cut is among `cones`: count the uncut ones instead
        volume += own[g].volume - cut(own[g], n, offset) - (own_cut[g].volume - cut(own_cut[g], n, offset));
      return volume;
    };
    const int root = faces.facets[faces.start[face]];
    Eigen::Vector3d best_n = in.hull->normals()[root];
    int own_binding = -1, best_binding = -1;  // best_binding: of the best tilted plane, if any
    double best_offset = offset_of(best_n, own_binding);
    double best = kept(best_n, best_offset);
    const double min_offset = 0.25 * best_offset;  // a tilt may not bring the plane much nearer the query
    // Compass search on the sphere of normals: steps of 0.4 (22 degrees) down to 0.025 (1.4 degrees), four
    // directions each, turned by 45 degrees from one step size to the next. Four directions instead of eight
    // gave the same volume on the KITTI scans (384 against 383 m^3) at half the cost.
    // The search directions come from one sideways axis fixed per face (projected on the current normal):
    // the coordinate axis along which the normal has its smallest component, components within
    // kAxisTie of each other counting as equal (the lower axis wins). Eigen's unitOrthogonal() decides on
    // components 1e-12 of the largest, so a box face's normal (0, 0, -1) perturbed by rounding (1e-11: a
    // cloud moved 1e6 m away) turned the whole search by an arbitrary angle and ended elsewhere.
    const Eigen::Vector3d sideways = Eigen::Vector3d::Unit(sideways_axis(best_n));
    int level = 0;
    for (double step = 0.4; step > 0.02; step *= 0.5, ++level) {
      for (bool moved = true; moved;) {
        moved = false;
        const Eigen::Vector3d e1 = (sideways - sideways.dot(best_n) * best_n).normalized();
        const Eigen::Vector3d e2 = best_n.cross(e1);
        const Eigen::Vector3d centre = best_n;
        for (int k = 0; k < 4; ++k) {
          const double angle = (k + 0.5 * (level % 2)) * M_PI / 2.0;
          const Eigen::Vector3d n =
              (centre + step * (std::cos(angle) * e1 + std::sin(angle) * e2)).normalized();
          int binding = -1;
          const double offset = offset_of(n, binding);
          if (!(offset > min_offset)) continue;
          const double volume = kept(n, offset);
          if (volume > best + kMinRelativeGain * std::abs(best) + kMinGain_m3)  // strictly more
            best = volume, best_n = n, best_offset = offset, best_binding = binding, moved = true;
        }
      }
    }
    if (best_binding < 0) continue;  // the face's own plane was best
    for (int k = faces.start[face]; k < faces.start[face + 1]; ++k) {
      Plane& p = planes[faces.facets[k]];
      p.n = best_n;
      p.offset = best_offset;
      p.source.kind = PlaneSource::Kind::fixed;
      p.source.fixed_normal = best_n;
      p.source.offset_ref = star_refs[best_binding];
    }
  }
}

}  // namespace topomap::polytope::detail
