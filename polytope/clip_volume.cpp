#include "polytope/clip_volume.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace topomap::polytope {

namespace {

/// A vertex this close to a cutting plane (metres) is on it.
constexpr double kOnPlane_m = 1e-12;

void make_box(const std::array<double, 6>& extent, ClipPolyhedron& box) {
  // extent: the offsets of faces -x, +x, -y, +y, -z, +z (box_face order): the box is [-e0, e1] x ...
  const Eigen::Vector3d lo(-extent[0], -extent[2], -extent[4]), hi(extent[1], extent[3], extent[5]);
  // Per box face, its four corners in order around it (corner index bits: x, y, z).
  static constexpr int kRings[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  box.faces.clear(), box.pool.clear();
  for (int face = 0; face < 6; ++face) {
    box.faces.push_back({extent[static_cast<std::size_t>(face)], box.pool.size(), 4});
    for (int c : kRings[face])
      box.pool.emplace_back(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
  }
}

/// A monotonic stand-in for atan2(y, x) in [0, 4) (the "diamond angle"): orders points around a centre
/// without trigonometry.
double pseudo_angle(double x, double y) {
  const double l1 = std::abs(x) + std::abs(y);
  if (!(l1 > 0.0)) return 0.0;
  const double p = x / l1;
  return y < 0.0 ? 3.0 + p : 1.0 - p;
}

/// `in` cut by {n.x <= offset} into `out`, the cut's new vertices closing it as a face of that plane.
/// Returns false, `out` untouched, when no vertex of `in` is beyond the plane (nothing to cut).
bool clip(const ClipPolyhedron& in, const Eigen::Vector3d& n, double offset, ClipPolyhedron& out) {
  thread_local std::vector<double> height;  // n.x - offset per pool vertex, metres
  height.resize(in.pool.size());
  double highest = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < in.pool.size(); ++k) {
    height[k] = n.dot(in.pool[k]) - offset;
    highest = std::max(highest, height[k]);
  }
  if (!(highest > kOnPlane_m)) return false;
  thread_local std::vector<Eigen::Vector3d> cut;
  out.faces.clear(), out.pool.clear(), cut.clear();
  for (const ClipPolyhedron::Face& f : in.faces) {
    const std::size_t begin = out.pool.size();
    for (std::size_t i = 0; i < f.count; ++i) {
      const std::size_t ia = f.begin + i, ib = f.begin + (i + 1 == f.count ? 0 : i + 1);
      const Eigen::Vector3d& a = in.pool[ia];
      const Eigen::Vector3d& b = in.pool[ib];
      const double da = height[ia], db = height[ib];
      if (da <= kOnPlane_m) out.pool.push_back(a);
      if (std::abs(da) <= kOnPlane_m) cut.push_back(a);
      if ((da < -kOnPlane_m && db > kOnPlane_m) || (da > kOnPlane_m && db < -kOnPlane_m)) {
        out.pool.push_back(a + (b - a) * (da / (da - db)));
        cut.push_back(out.pool.back());
      }
    }
    if (out.pool.size() - begin >= 3)
      out.faces.push_back({f.offset, begin, out.pool.size() - begin});
    else
      out.pool.resize(begin);
  }
  if (cut.size() < 3) return true;
  // The new face: its vertices in order of angle about their centroid, in the plane (duplicates, a vertex
  // found from each face it is on, give zero-area triangles).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : cut) centre += x;
  centre /= static_cast<double>(cut.size());
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  thread_local std::vector<std::pair<double, std::size_t>> angle;
  angle.clear();
  for (std::size_t i = 0; i < cut.size(); ++i)
    angle.emplace_back(pseudo_angle((cut[i] - centre).dot(u), (cut[i] - centre).dot(v)), i);
  std::sort(angle.begin(), angle.end());
  out.faces.push_back({offset, out.pool.size(), cut.size()});
  for (const auto& [a, i] : angle) out.pool.push_back(cut[i]);
  return true;
}

/// Clips `poly` in place (through `scratch`).
void clip_in_place(ClipPolyhedron& poly, const Eigen::Vector3d& n, double offset, ClipPolyhedron& scratch) {
  if (clip(poly, n, offset, scratch)) std::swap(poly, scratch);
}

/// The divergence theorem: the sum over faces of offset * area / 3, offsets signed (any origin).
double volume(const ClipPolyhedron& poly) {
  double sum = 0.0;
  for (const ClipPolyhedron::Face& f : poly.faces) {
    const Eigen::Vector3d& v0 = poly.pool[f.begin];
    Eigen::Vector3d twice_area = Eigen::Vector3d::Zero();
    for (std::size_t i = 1; i + 1 < f.count; ++i)
      twice_area += (poly.pool[f.begin + i] - v0).cross(poly.pool[f.begin + i + 1] - v0);
    sum += f.offset * twice_area.norm() / 6.0;
  }
  return sum;
}

}  // namespace

bool PlaneSwapVolume::assign(const Planes& planes) {
  planes_ = planes;
  std::array<double, 6> extent{};
  std::array<bool, 6> found{};
  for (const Plane& p : planes)
    if (p.source.kind == PlaneSource::Kind::box && p.source.box_face >= 0 && p.source.box_face < 6) {
      extent[static_cast<std::size_t>(p.source.box_face)] = p.offset;
      found[static_cast<std::size_t>(p.source.box_face)] = true;
    }
  box_.faces.clear(), box_.pool.clear();
  if (!std::all_of(found.begin(), found.end(), [](bool f) { return f; })) return false;
  make_box(extent, box_);
  return true;
}

double PlaneSwapVolume::volume_m3() const {
  if (box_.faces.empty()) return 0.0;
  thread_local ClipPolyhedron poly, scratch;
  poly = box_;
  for (const Plane& p : planes_)
    if (p.source.kind != PlaneSource::Kind::box && poly.faces.size() >= 4)
      clip_in_place(poly, p.n, p.offset, scratch);
  return poly.faces.size() >= 4 ? volume(poly) : 0.0;
}

double PlaneSwapVolume::beyond(const Plane& away, const Plane* inside, std::size_t n_inside,
                               std::size_t skip) const {
  thread_local ClipPolyhedron region, scratch;
  // Each clip that leaves the region whole costs a test of its vertices only. The planes nearest in
  // direction to `away` first: those bound the region beyond it, so that it is small when the others are
  // tested.
  thread_local std::vector<std::pair<double, std::size_t>> by_direction;
  region = box_;
  clip_in_place(region, -away.n, -away.offset, scratch);
  for (std::size_t k = 0; k < n_inside && region.faces.size() >= 4; ++k)
    clip_in_place(region, inside[k].n, inside[k].offset, scratch);
  by_direction.clear();
  for (std::size_t j = 0; j < planes_.size(); ++j)
    if (j != skip && planes_[j].source.kind != PlaneSource::Kind::box)
      by_direction.emplace_back(-planes_[j].n.dot(away.n), j);
  std::sort(by_direction.begin(), by_direction.end());
  for (std::size_t k = 0; k < by_direction.size() && region.faces.size() >= 4; ++k) {
    const Plane& p = planes_[by_direction[k].second];
    clip_in_place(region, p.n, p.offset, scratch);
  }
  return region.faces.size() >= 4 ? volume(region) : 0.0;
}

double PlaneSwapVolume::gain_m3(std::size_t i, const Plane& replacement, double at_least) const {
  return gain_m3(i, &replacement, 1, at_least);
}

double PlaneSwapVolume::gain_m3(std::size_t i, const Planes& replacements, double at_least) const {
  return gain_m3(i, replacements.data(), replacements.size(), at_least);
}

double PlaneSwapVolume::gain_m3(std::size_t i, const Plane* replacements, std::size_t count,
                                double at_least) const {
  if (box_.faces.empty()) return 0.0;
  const double gained = beyond(planes_[i], replacements, count, i);  // beyond plane i, inside the rest
  if (!(gained > at_least)) return gained;                           // the gain is at most that
  // What leaves the polytope, in disjoint parts: beyond replacement k, inside the ones before it (and plane
  // i, among the others).
  double lost = 0.0;
  for (std::size_t k = 0; k < count; ++k) lost += beyond(replacements[k], replacements, k, planes_.size());
  return gained - lost;
}

void PlaneSwapVolume::replace(std::size_t i, const Plane& replacement) {
  planes_[i] = replacement;
}

void PlaneSwapVolume::replace(std::size_t i, const Planes& replacements) {
  if (replacements.empty()) {
    planes_[i].offset = std::numeric_limits<double>::infinity();
  } else {
    planes_[i] = replacements.front();
    planes_.insert(planes_.end(), replacements.begin() + 1, replacements.end());
  }
}

}  // namespace topomap::polytope
