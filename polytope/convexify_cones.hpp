#pragma once
/// \file
/// Internal to orient_faces() (convexify_orient.cpp): the cones from the query through the hull's facets,
/// and the volume a plane cuts off them, the quantity the orientation search maximises. A header so that
/// the one file using it inlines the per-cone arithmetic.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "polytope/convexify.hpp"
#include "polytope/convexify_orient.hpp"

namespace topomap::polytope::detail {

struct Cone {
  std::array<Eigen::Vector3d, 3> v;  ///< the tetrahedron (query, v0, v1, v2), query frame
  double volume;                     ///< m^3
  double reach;                      ///< largest |v_k|: a plane at least this far from the query keeps all
};

/// Facet i's cone from the query, cut at the plane parallel to its facet at `offset` (metres).
inline Cone cone_of(const OrientInput& in, int facet, double offset) {
  const double scale = offset / in.hull->offsets()[facet];
  const auto& t = in.hull->triangles()[facet];
  Cone c;
  for (int k = 0; k < 3; ++k) c.v[k] = scale * (*in.star)[t[k]];
  c.volume = std::abs(c.v[0].dot(c.v[1].cross(c.v[2]))) / 6.0;
  c.reach = std::max({c.v[0].norm(), c.v[1].norm(), c.v[2].norm()});
  return c;
}

/// Volume the plane {x : n.x <= offset} takes off a cone whose vertices are at heights h_k = n.v_k, m^3.
inline double cut(const Cone& c, double h0, double h1, double h2, double offset) {
  if (h0 <= offset && h1 <= offset && h2 <= offset) return 0.0;
  return c.volume * (1.0 - clipped_tetra_fraction(h0, h1, h2, offset));
}

inline double cut(const Cone& c, const Eigen::Vector3d& n, double offset) {
  return cut(c, n.dot(c.v[0]), n.dot(c.v[1]), n.dot(c.v[2]), offset);
}

/// The cones of every facet in structure-of-arrays form, sorted by reach (farthest first): the heights of
/// all cones' vertices above a plane are computed in contiguous (vectorised) loops, and only the cones
/// reaching beyond it are clipped.
struct ConeArrays {
  std::vector<Cone> sorted;
  std::vector<double> v[3][3];  ///< v[k][axis][i]: vertex k of cone i, query frame, metres
  std::vector<double> reach;
  std::vector<double> h[3];              ///< scratch: the heights n.v_k of the plane being evaluated, metres
  std::vector<std::uint32_t> cut_index;  ///< scratch: the cones with a vertex beyond it

  void assign() {
    std::sort(sorted.begin(), sorted.end(), [](const Cone& x, const Cone& y) { return x.reach > y.reach; });
    const std::size_t count = sorted.size();
    for (int k = 0; k < 3; ++k) {
      for (int a = 0; a < 3; ++a) {
        v[k][a].resize(count);
        for (std::size_t i = 0; i < count; ++i) v[k][a][i] = sorted[i].v[k][a];
      }
      h[k].resize(count);
    }
    cut_index.resize(count);
    reach.resize(count);
    for (std::size_t i = 0; i < count; ++i) reach[i] = sorted[i].reach;
  }

  /// Total volume the plane {x : n.x <= offset} takes off the cones, m^3.
  double total_cut(const Eigen::Vector3d& n, double offset) {
    // Only cones reaching beyond the plane's distance can be cut: a prefix of the sorted cones.
    const auto end = std::partition_point(reach.begin(), reach.end(), [&](double r) { return r > offset; });
    const std::size_t count = static_cast<std::size_t>(end - reach.begin());
    const double nx = n.x(), ny = n.y(), nz = n.z();
    for (int k = 0; k < 3; ++k) {
      const double *x = v[k][0].data(), *y = v[k][1].data(), *z = v[k][2].data();
      double* height = h[k].data();
      for (std::size_t i = 0; i < count; ++i) height[i] = nx * x[i] + ny * y[i] + nz * z[i];
    }
    // About a third of the scanned cones are cut: list them without a branch, then clip only those.
    std::size_t n_cut = 0;
    for (std::size_t i = 0; i < count; ++i) {
      cut_index[n_cut] = static_cast<std::uint32_t>(i);
      n_cut += std::max({h[0][i], h[1][i], h[2][i]}) > offset ? 1 : 0;
    }
    double total = 0.0;
    for (std::size_t c = 0; c < n_cut; ++c) {
      const std::size_t i = cut_index[c];
      total += sorted[i].volume * (1.0 - clipped_tetra_fraction(h[0][i], h[1][i], h[2][i], offset));
    }
    return total;
  }
};

}  // namespace topomap::polytope::detail
