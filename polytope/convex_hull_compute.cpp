// The quickhull driver: from an initial simplex (compute) or from the hull of a subset (extend).
#include <cmath>

#include "polytope/convex_hull.hpp"

namespace topomap::polytope {

void ConvexHull3::reset(std::size_t n_points) {
  faces_.clear();
  pending_.clear();
  free_faces_.clear();
  triangles_.clear();
  normals_.clear();
  offsets_.clear();
  vertices_.clear();
  skipped_ = 0;
  adopted_ = false;
  next_.assign(n_points, -1);
  is_vertex_.assign(n_points, 0);
}

void ConvexHull3::expand(const std::vector<Eigen::Vector3d>& points, double tolerance) {
  while (!pending_.empty()) {
    const int f = pending_.back();
    if (!faces_[f].alive || faces_[f].head < 0) {
      pending_.pop_back();
      continue;
    }
    const int eye = faces_[f].furthest;
    if (add_point(f, points, tolerance)) continue;
    // Leave the eye out: drop it from its face's outside set and pick that face's next furthest.
    ++skipped_;
    Face& face = faces_[f];
    int kept = -1;
    face.furthest = -1;
    face.furthest_distance = 0.0;
    for (int q = face.head; q >= 0;) {
      const int next = next_[q];
      if (q != eye) {
        next_[q] = kept;
        kept = q;
        const double d = face.n.dot(points[q]) - face.offset;
        if (d > face.furthest_distance) face.furthest_distance = d, face.furthest = q;
      }
      q = next;
    }
    face.head = kept;
    if (face.furthest < 0 && kept >= 0) face.furthest = kept;
  }
  collect(points.size());
  fill_edge_normals(points);
}

bool ConvexHull3::compute(const std::vector<Eigen::Vector3d>& points, double tolerance) {
  reset(points.size());
  if (points.size() < 4 || !initial_simplex(points, tolerance)) return false;
  for (int f = 0; f < 4; ++f) pending_.push_back(f);
  expand(points, tolerance);
  return true;
}

void ConvexHull3::extend(const std::vector<Eigen::Vector3d>& points, const ConvexHull3& seed,
                         const std::vector<int>& seed_points, const std::vector<std::pair<int, int>>& outside,
                         double tolerance) {
  reset(points.size());
  const std::size_t n_seed = seed.triangles_.size();
  for (std::size_t t = 0; t < n_seed; ++t) {
    Face f;
    for (int k = 0; k < 3; ++k) f.v[k] = seed_points[seed.triangles_[t][k]];
    f.nbr = seed.neighbors_[t];
    f.n = seed.normals_[t];
    f.offset = seed.offsets_[t];
    f.head = -1;
    f.furthest = -1;
    f.furthest_distance = 0.0;
    f.alive = true;
    f.visible = false;
    faces_.push_back(f);
  }
  for (const auto& [point, face] : outside) {
    const double above = faces_[face].n.dot(points[point]) - faces_[face].offset;
    if (above > tolerance) assign(point, face, above);
  }
  for (std::size_t t = 0; t < n_seed; ++t) pending_.push_back(static_cast<int>(t));
  expand(points, tolerance);
}

}  // namespace topomap::polytope
