#include "polytope/convex_hull.hpp"

#include <algorithm>
#include <cmath>

namespace topomap::polytope {

namespace {
double squared_distance_to_line(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& unit_dir) {
  const Eigen::Vector3d r = p - a;
  const double along = r.dot(unit_dir);
  return r.squaredNorm() - along * along;
}
}  // namespace

int ConvexHull3::add_face(int a, int b, int c, const std::vector<Eigen::Vector3d>& p) {
  // Reuse a deleted face's slot: the faces in use stay few and close together in memory.
  int slot;
  if (free_faces_.empty()) {
    slot = static_cast<int>(faces_.size());
    faces_.emplace_back();
  } else {
    slot = free_faces_.back();
    free_faces_.pop_back();
  }
  Face& f = faces_[slot];
  f.v = {a, b, c};
  f.nbr = {-1, -1, -1};
  const Eigen::Vector3d n = (p[b] - p[a]).cross(p[c] - p[a]);
  const double len = n.norm();
  f.n = len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitZ();
  f.offset = f.n.dot(p[a]);
  f.head = -1;
  f.furthest = -1;
  f.furthest_distance = 0.0;
  f.alive = true;
  f.visible = false;
  return slot;
}

void ConvexHull3::assign(int point, int face, double distance) {
  Face& f = faces_[face];
  next_[point] = f.head;
  f.head = point;
  if (distance > f.furthest_distance) {
    f.furthest_distance = distance;
    f.furthest = point;
  }
}

bool ConvexHull3::initial_simplex(const std::vector<Eigen::Vector3d>& p, double tol) {
  std::array<int, 6> extreme{0, 0, 0, 0, 0, 0};
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      if (p[i][axis] < p[extreme[2 * axis]][axis]) extreme[2 * axis] = i;
      if (p[i][axis] > p[extreme[2 * axis + 1]][axis]) extreme[2 * axis + 1] = i;
    }
  }
  int i0 = 0, i1 = 0;
  double best = -1.0;
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b) {
      const double d = (p[extreme[a]] - p[extreme[b]]).squaredNorm();
      if (d > best) best = d, i0 = extreme[a], i1 = extreme[b];
    }
  if (std::sqrt(best) <= tol) return false;
  const Eigen::Vector3d dir = (p[i1] - p[i0]).normalized();
  int i2 = -1;
  best = tol * tol;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const double d = squared_distance_to_line(p[i], p[i0], dir);
    if (d > best) best = d, i2 = i;
  }
  if (i2 < 0) return false;
  const Eigen::Vector3d n = (p[i1] - p[i0]).cross(p[i2] - p[i0]).normalized();
  int i3 = -1;
  best = tol;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const double d = std::abs(n.dot(p[i] - p[i0]));
    if (d > best) best = d, i3 = i;
  }
  if (i3 < 0) return false;
  if (n.dot(p[i3] - p[i0]) > 0.0) std::swap(i1, i2);  // base (i0,i1,i2) must face away from i3
  add_face(i0, i1, i2, p);
  add_face(i1, i0, i3, p);
  add_face(i2, i1, i3, p);
  add_face(i0, i2, i3, p);
  for (int f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k)
      for (int g = 0; g < 4; ++g)
        for (int j = 0; j < 3; ++j)
          if (faces_[g].v[j] == faces_[f].v[(k + 1) % 3] && faces_[g].v[(j + 1) % 3] == faces_[f].v[k])
            faces_[f].nbr[k] = g;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    if (i == i0 || i == i1 || i == i2 || i == i3) continue;
    int best_face = -1;
    double best_distance = tol;
    for (int f = 0; f < 4; ++f) {
      const double d = faces_[f].n.dot(p[i]) - faces_[f].offset;
      if (d > best_distance) best_distance = d, best_face = f;
    }
    if (best_face >= 0) assign(i, best_face, best_distance);
  }
  return true;
}

// Depth-first walk over the faces the eye sees; emits the horizon edges in boundary order.
void ConvexHull3::horizon(int face, int from_edge, const Eigen::Vector3d& eye, double tol) {
  for (int i = (from_edge < 0 ? 0 : 1); i < 3; ++i) {
    const int k = (from_edge < 0 ? 0 : from_edge) + i;
    const int edge = k % 3;
    const int g = faces_[face].nbr[edge];
    if (faces_[g].visible) continue;
    if (faces_[g].n.dot(eye) - faces_[g].offset > tol) {
      faces_[g].visible = true;
      visible_.push_back(g);
      int back = 0;
      while (faces_[g].nbr[back] != face) ++back;
      horizon(g, back, eye, tol);
    } else {
      horizon_.emplace_back(face, edge);
    }
  }
}

bool ConvexHull3::add_point(int start, const std::vector<Eigen::Vector3d>& p, double tol) {
  const int eye = faces_[start].furthest;
  visible_.assign(1, start);
  horizon_.clear();
  faces_[start].visible = true;
  horizon(start, -1, p[eye], tol);
  // The visible region must be a disk: its boundary one cycle through distinct vertices.
  bool disk = horizon_.size() >= 3;
  for (std::size_t i = 0; disk && i < horizon_.size(); ++i) {
    const auto [f, k] = horizon_[i];
    const auto [g, j] = horizon_[(i + 1) % horizon_.size()];
    disk = faces_[f].v[(k + 1) % 3] == faces_[g].v[j] && !is_vertex_[faces_[f].v[k]];
    is_vertex_[faces_[f].v[k]] = 1;
  }
  for (const auto& [f, k] : horizon_) is_vertex_[faces_[f].v[k]] = 0;
  if (!disk) {
    for (int f : visible_) faces_[f].visible = false;
    return false;
  }
  new_faces_.clear();
  for (const auto& [f, k] : horizon_) {
    const int outside = faces_[f].nbr[k];
    const int nf = add_face(faces_[f].v[k], faces_[f].v[(k + 1) % 3], eye, p);
    faces_[nf].nbr[0] = outside;
    for (int& back : faces_[outside].nbr)
      if (back == f) back = nf;
    new_faces_.push_back(nf);
  }
  const std::size_t h = new_faces_.size();
  for (std::size_t i = 0; i < h; ++i) {
    faces_[new_faces_[i]].nbr[1] = new_faces_[(i + 1) % h];
    faces_[new_faces_[i]].nbr[2] = new_faces_[(i + h - 1) % h];
  }
  // The new faces' planes side by side, for the loop below. An orphaned point goes to the new face it is
  // furthest above: the first face it sees would do in exact arithmetic, but on nearly coplanar input that
  // picks eyes barely above their faces, whose visible regions come out ragged (found at 1e6 m offsets).
  new_planes_.resize(h);
  for (std::size_t i = 0; i < h; ++i) {
    const Face& nf = faces_[new_faces_[i]];
    new_planes_[i] = {nf.n.x(), nf.n.y(), nf.n.z(), nf.offset};
  }
  for (int f : visible_) {
    faces_[f].alive = false;
    for (int q = faces_[f].head; q >= 0;) {
      const int next = next_[q];
      if (q != eye) {
        const Eigen::Vector3d& x = p[q];
        std::size_t best = h;
        double best_above = tol;
        for (std::size_t i = 0; i < h; ++i) {
          const auto& plane = new_planes_[i];
          const double above = plane[0] * x.x() + plane[1] * x.y() + plane[2] * x.z() - plane[3];
          if (above > best_above) best_above = above, best = i;
        }
        if (best < h) assign(q, new_faces_[best], best_above);
      }
      q = next;
    }
  }
  for (int nf : new_faces_) pending_.push_back(nf);
  free_faces_.insert(free_faces_.end(), visible_.begin(), visible_.end());
  return true;
}

}  // namespace topomap::polytope
