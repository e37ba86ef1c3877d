// Result extraction and point location on a computed hull.
#include "polytope/convex_hull.hpp"

namespace topomap::polytope {

void ConvexHull3::collect(std::size_t n_points) {
  is_vertex_.assign(n_points, 0);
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
    for (int v : f.v) is_vertex_[v] = 1;
  }
  for (std::size_t i = 0; i < n_points; ++i)
    if (is_vertex_[i]) vertices_.push_back(static_cast<int>(i));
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
