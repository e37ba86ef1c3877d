// Result extraction and point location on a computed hull.
#include "polytope/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace topomap::polytope {

namespace {
/// Largest ratio of the two far vertices' lever arms accepted at a concave edge whose nearer far vertex is
/// within the quickhull's coplanar decision (2 tolerances) of the other plane.
constexpr double kSliverLeverArm = 1000.0;
}  // namespace

void ConvexHull3::collect(std::size_t n_points) {
  alive_index_.assign(faces_.size(), -1);
  neighbors_.clear();
  for (std::size_t i = 0; i < faces_.size(); ++i)
    if (faces_[i].alive)
      alive_index_[i] = static_cast<int>(neighbors_.size()), neighbors_.push_back(faces_[i].nbr);
  for (auto& nbr : neighbors_)
    for (int& g : nbr) g = alive_index_[g];
  for (const Face& f : faces_) {
    if (!f.alive) continue;
    triangles_.push_back(f.v);
    normals_.push_back(f.n);
    offsets_.push_back(f.offset);
  }
  collect_vertices(n_points);
}

void ConvexHull3::collect_vertices(std::size_t n_points) {
  is_vertex_.assign(n_points, 0);
  for (const auto& t : triangles_)
    for (int v : t) is_vertex_[v] = 1;
  vertices_.clear();
  for (std::size_t i = 0; i < n_points; ++i)
    if (is_vertex_[i]) vertices_.push_back(static_cast<int>(i));
}

void ConvexHull3::fill_edge_normals(const std::vector<Eigen::Vector3d>& points) {
  edge_normals_.resize(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int k = 0; k < 3; ++k)
      edge_normals_[t][k] = points[triangles_[t][k]].cross(points[triangles_[t][(k + 1) % 3]]);
}

bool ConvexHull3::adopt(const std::vector<Eigen::Vector3d>& points,
                        const std::vector<std::array<int, 3>>& triangles,
                        const std::vector<Eigen::Vector3d>& normals, const std::vector<double>& offsets) {
  reset(points.size());
  triangles_ = triangles;
  normals_ = normals;
  offsets_ = offsets;
  std::unordered_map<std::uint64_t, int> edge_owner;  // directed edge a -> b: the triangle holding it
  auto key = [](int a, int b) { return static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint32_t>(b); };
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int k = 0; k < 3; ++k)
      edge_owner[key(triangles_[t][k], triangles_[t][(k + 1) % 3])] = static_cast<int>(t);
  neighbors_.assign(triangles_.size(), {-1, -1, -1});
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto twin = edge_owner.find(key(triangles_[t][(k + 1) % 3], triangles_[t][k]));
      if (twin == edge_owner.end()) return false;
      neighbors_[t][k] = twin->second;
    }
  collect_vertices(points.size());
  fill_edge_normals(points);
  adopted_ = true;
  return !triangles_.empty();
}

bool ConvexHull3::valid_around_origin(const std::vector<Eigen::Vector3d>& points, double tolerance,
                                      double slack) const {
  if (skipped_ > 0 || triangles_.empty()) return false;
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    // Normals are unit by construction (add_face, or qhull's); a degenerate triangle's stand-in normal fails
    // the orientation test or the plane-through-the-triangle test.
    const Eigen::Vector3d& n = normals_[t];
    if (!(offsets_[t] > tolerance)) return false;
    const auto& v = triangles_[t];
    if (!((points[v[1]] - points[v[0]]).cross(points[v[2]] - points[v[0]]).dot(n) > 0.0)) return false;
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(n.dot(points[v[k]]) - offsets_[t]) <= slack)) return false;
    for (int k = 0; k < 3; ++k) {
      // The edge's concavity is the smaller of the two far-vertex heights: the far vertex of the neighbour
      // above this plane, and this triangle's far vertex above the neighbour's plane. Both measure one
      // dihedral angle, each times its own lever arm (the far vertex's distance from the edge line); the
      // two-triangle surface lies within the smaller of them of its convex envelope. A sliver next to a
      // large facet, its apex within tolerance of that facet's plane (what the quickhull's coplanar
      // decision makes), puts the large facet's far vertex hundreds of tolerances above the sliver's plane
      // though the surface is convex to within a tolerance (5-million-point rooms: 1.5e-7 m for 3.4e-10 m).
      const int u = neighbors_[t][k];
      if (u < 0 || u >= static_cast<int>(triangles_.size())) return false;  // a broken neighbour table
      const auto& w = triangles_[u];
      const int far = w[0] + w[1] + w[2] - v[k] - v[(k + 1) % 3];  // w holds the edge's two ends and it
      const int own = v[(k + 2) % 3];
      if (far < 0 || far >= static_cast<int>(points.size())) return false;
      const double above_this = n.dot(points[far]) - offsets_[t];
      const double above_that = normals_[u].dot(points[own]) - offsets_[u];
      const double nearer = std::min(above_this, above_that), farther = std::max(above_this, above_that);
      if (!(farther <= slack || (nearer <= 2.0 * tolerance && farther <= kSliverLeverArm * slack)))
        return false;
    }
  }
  return true;
}

int ConvexHull3::locate(const Eigen::Vector3d& x, int start) const {
  const int n = static_cast<int>(triangles_.size());
  int t = (start >= 0 && start < n) ? start : 0;
  // Walk towards the triangle whose three edge planes through the origin all have x on their inner side.
  for (int step = 0; step < 64 + n / 4; ++step) {
    const auto& e = edge_normals_[t];
    int exit = -1;
    double worst = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double side = e[k].dot(x);
      if (side < worst) worst = side, exit = k;
    }
    if (exit < 0) return t;
    t = neighbors_[t][exit];
  }
  int best = 0;
  double best_ratio = -1e300;
  for (int i = 0; i < n; ++i) {
    const double ratio = normals_[i].dot(x) / offsets_[i];
    if (ratio > best_ratio) best_ratio = ratio, best = i;
  }
  return best;
}

}  // namespace topomap::polytope
