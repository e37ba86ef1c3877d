#include "tools/simulate/patches.hpp"

#include <array>
#include <cmath>

namespace topomap::simulate {

namespace {

constexpr double kPi = 3.14159265358979323846;

void add_box(const BoxObject& box, std::vector<Patch>& out) {
  const Eigen::Vector3d ax(std::cos(box.yaw), std::sin(box.yaw), 0.0);
  const Eigen::Vector3d ay(-std::sin(box.yaw), std::cos(box.yaw), 0.0);
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  const Eigen::Vector3d ex = ax * box.size.x();
  const Eigen::Vector3d ey = ay * box.size.y();
  const Eigen::Vector3d ez = up * box.size.z();
  const Eigen::Vector3d c0 =
      Eigen::Vector3d(box.center_xy.x(), box.center_xy.y(), box.base_z) - 0.5 * ex - 0.5 * ey;
  out.push_back({c0, ex, ez, true, box.label});
  out.push_back({c0 + ex, ey, ez, true, box.label});
  out.push_back({c0 + ex + ey, -ex, ez, true, box.label});
  out.push_back({c0 + ey, -ey, ez, true, box.label});
  out.push_back({c0 + ez, ex, ey, true, box.label});
}

/// Vertical prism around a circle of `sides` vertices (vertices on the circle).
void add_prism(const Eigen::Vector2d& center, double radius, double z0, double height, int sides,
               bool top_cap, SurfaceLabel label, std::vector<Patch>& out) {
  const auto rim = [&](int k, double z) {
    const double a = 2.0 * kPi * k / sides;
    return Eigen::Vector3d(center.x() + radius * std::cos(a), center.y() + radius * std::sin(a), z);
  };
  const Eigen::Vector3d ez(0.0, 0.0, height);
  for (int k = 0; k < sides; ++k) out.push_back({rim(k, z0), rim(k + 1, z0) - rim(k, z0), ez, true, label});
  if (!top_cap) return;
  const Eigen::Vector3d top(center.x(), center.y(), z0 + height);
  for (int k = 0; k < sides; ++k) {
    out.push_back({top, rim(k, z0 + height) - top, rim(k + 1, z0 + height) - top, false, label});
  }
}

void add_crown(const TreeObject& tree, std::vector<Patch>& out) {
  static const std::vector<Eigen::Vector3d> unit = icosphere_triangles();
  const Eigen::Vector3d center(tree.center_xy.x(), tree.center_xy.y(), tree.crown_center_z());
  for (std::size_t i = 0; i < unit.size(); i += 3) {
    const Eigen::Vector3d a = center + tree.crown_radius * unit[i];
    const Eigen::Vector3d b = center + tree.crown_radius * unit[i + 1];
    const Eigen::Vector3d c = center + tree.crown_radius * unit[i + 2];
    out.push_back({a, b - a, c - a, false, SurfaceLabel::crown});
  }
}

}  // namespace

std::vector<Eigen::Vector3d> icosphere_triangles() {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Eigen::Vector3d, 12> v = {
      Eigen::Vector3d(-1, p, 0),  Eigen::Vector3d(1, p, 0),   Eigen::Vector3d(-1, -p, 0),
      Eigen::Vector3d(1, -p, 0),  Eigen::Vector3d(0, -1, p),  Eigen::Vector3d(0, 1, p),
      Eigen::Vector3d(0, -1, -p), Eigen::Vector3d(0, 1, -p),  Eigen::Vector3d(p, 0, -1),
      Eigen::Vector3d(p, 0, 1),   Eigen::Vector3d(-p, 0, -1), Eigen::Vector3d(-p, 0, 1)};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::vector<Eigen::Vector3d> out;
  out.reserve(80 * 3);
  for (const auto& f : faces) {
    const Eigen::Vector3d a = v[f[0]].normalized();
    const Eigen::Vector3d b = v[f[1]].normalized();
    const Eigen::Vector3d c = v[f[2]].normalized();
    const Eigen::Vector3d ab = (a + b).normalized();
    const Eigen::Vector3d bc = (b + c).normalized();
    const Eigen::Vector3d ca = (c + a).normalized();
    for (const Eigen::Vector3d& q : {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca}) out.push_back(q);
  }
  return out;
}

std::vector<Patch> obstacle_patches(const World& world) {
  std::vector<Patch> out;
  for (const BoxObject& box : world.boxes) add_box(box, out);
  for (const PoleObject& pole : world.poles) {
    add_prism(pole.center_xy, pole.radius, pole.base_z, pole.height, kPoleSides, true, SurfaceLabel::pole,
              out);
  }
  for (const TreeObject& tree : world.trees) {
    add_prism(tree.center_xy, tree.trunk_radius, tree.base_z, tree.trunk_height, kTrunkSides, false,
              SurfaceLabel::trunk, out);
    add_crown(tree, out);
  }
  return out;
}

std::vector<Patch> ground_patches(const GroundHeightfield& ground) {
  std::vector<Patch> out;
  for (int iy = 0; iy < ground.cells_y(); ++iy) {
    for (int ix = 0; ix < ground.cells_x(); ++ix) {
      if (!ground.cell_present(ix, iy)) continue;
      const Eigen::Vector3d v00 = ground.vertex(ix, iy);
      const Eigen::Vector3d v11 = ground.vertex(ix + 1, iy + 1);
      out.push_back({v00, ground.vertex(ix + 1, iy) - v00, v11 - v00, false, SurfaceLabel::ground});
      out.push_back({v00, v11 - v00, ground.vertex(ix, iy + 1) - v00, false, SurfaceLabel::ground});
    }
  }
  return out;
}

std::vector<Triangle> triangulate(const std::vector<Patch>& patches) {
  std::vector<Triangle> out;
  out.reserve(patches.size() * 2);
  for (const Patch& p : patches) {
    out.push_back({p.corner, p.corner + p.e1,
                   p.corner + p.e2 + (p.parallelogram ? p.e1 : Eigen::Vector3d::Zero()), p.label});
    if (p.parallelogram) out.push_back({p.corner, p.corner + p.e1 + p.e2, p.corner + p.e2, p.label});
  }
  return out;
}

}  // namespace topomap::simulate
