#pragma once
/// \file
/// Volumes of a box cut by planes, by clipping its faces: a cheap measure for the turning's comparisons.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

#include "polytope/plane.hpp"

namespace topomap::polytope {

/// A convex polyhedron as its faces: per face its plane's offset and its vertices in order around it, in flat
/// buffers (`count` vertices from `begin` in `pool`).
struct ClipPolyhedron {
  struct Face {
    double offset;  ///< n.x on the face, metres (the normal is not kept: the volume needs only the offset)
    std::size_t begin, count;
  };
  std::vector<Face> faces;
  std::vector<Eigen::Vector3d> pool;
};

/// Volumes of the polytope of a set of planes, and how it changes when one plane is replaced, by clipping
/// (Sutherland-Hodgman per face, each cut closed by the polygon of its new vertices; vertices within 1e-12 m
/// of a plane are on it). The planes are in the query frame with the origin inside them all, and the six box
/// faces (PlaneSource::Kind::box, one per face) among them: the box is the starting polyhedron. No
/// redundancy removal, faces or check (halfspace_intersection.hpp does those): the turning compares
/// candidates with it, and the polytope it chooses is reduced and verified as any other.
class PlaneSwapVolume {
 public:
  /// Takes `planes`; false when a box face is missing.
  bool assign(const Planes& planes);
  /// The polytope's volume, m^3 (clips the box by every plane).
  double volume_m3() const;
  /// How much the volume grows (m^3, negative when it shrinks) when planes[i] is replaced by `replacement`
  /// (an offset of +infinity drops it): the region beyond plane i that the replacement and the others
  /// bound, less the region of the polytope beyond the replacement. Both are clipped from the box beyond a
  /// plane, so most planes leave them untouched: no clip of the whole polytope. When the region gained is
  /// at most `at_least` (m^3), returns that region's volume, an upper bound of the gain, without the loss.
  double gain_m3(std::size_t i, const Plane& replacement,
                 double at_least = -std::numeric_limits<double>::infinity()) const;
  /// The same for planes[i] replaced by several planes (the splitting's): the region beyond plane i that all
  /// of `replacements` and the others bound, less the part of the polytope outside one of `replacements`
  /// (in disjoint parts: beyond replacement k and inside those before it, each clipped from the box beyond
  /// it as above).
  double gain_m3(std::size_t i, const Planes& replacements,
                 double at_least = -std::numeric_limits<double>::infinity()) const;
  /// Replaces planes[i] (after a gain_m3 that was taken).
  void replace(std::size_t i, const Plane& replacement);
  /// Replaces planes[i] by the first of `replacements` and appends the others.
  void replace(std::size_t i, const Planes& replacements);

 private:
  /// Both gain_m3: plane i replaced by `count` planes from `replacements`.
  double gain_m3(std::size_t i, const Plane* replacements, std::size_t count, double at_least) const;
  /// The volume of the box beyond `away`, inside every plane of `inside` and every plane but `skip`.
  double beyond(const Plane& away, const Plane* inside, std::size_t n_inside, std::size_t skip) const;
  Planes planes_;
  ClipPolyhedron box_;
};

}  // namespace topomap::polytope
