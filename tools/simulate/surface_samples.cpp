#include "tools/simulate/surface_samples.hpp"

#include "io/atomic_file.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tools/simulate/ground_passes.hpp"
#include "tools/simulate/patches.hpp"
#include "tools/simulate/path_samples.hpp"

namespace topomap::simulate {

namespace {

/// Grid points of one patch: cell centres of a parallelogram, or barycentric grid points of a triangle.
template <typename Emit>
void sample_patch(const Patch& p, double spacing, Emit&& emit) {
  if (p.parallelogram) {
    const int n1 = std::max(1, static_cast<int>(std::ceil(p.e1.norm() / spacing)));
    const int n2 = std::max(1, static_cast<int>(std::ceil(p.e2.norm() / spacing)));
    for (int i = 0; i < n1; ++i)
      for (int j = 0; j < n2; ++j) emit(p.corner + (i + 0.5) / n1 * p.e1 + (j + 0.5) / n2 * p.e2);
    return;
  }
  const double longest = std::max({p.e1.norm(), p.e2.norm(), (p.e2 - p.e1).norm()});
  const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j)
      emit(p.corner + static_cast<double>(i) / n * p.e1 + static_cast<double>(j) / n * p.e2);
}

bool inside_a_crown(const Eigen::Vector3d& p, const World& world) {
  for (const TreeObject& tree : world.trees) {
    const Eigen::Vector3d c(tree.center_xy.x(), tree.center_xy.y(), tree.crown_center_z());
    // The icosphere's faces lie at least 0.93 R from its centre; 0.9 R is safely inside.
    if ((p - c).norm() < 0.9 * tree.crown_radius) return true;
  }
  return false;
}

/// Whether pass p's ground is the one sampled at xy: the lowest of the grounds there (the first pass of
/// equal height), so that no pass's free space, above its own ground, contains another pass's samples.
bool lowest_at(const World& world, std::size_t p, const Eigen::Vector2d& xy, double z) {
  for (std::size_t q = 0; q < world.grounds.size(); ++q) {
    if (q == p) continue;
    const std::optional<double> other = world.grounds[q].height_at(xy.x(), xy.y());
    if (other && (*other < z || (*other == z && q < p))) return false;
  }
  return true;
}

/// Pass p's ground on an x-y grid of `spacing` in the cells within `ground_radius` of the path.
void sample_ground(const World& world, std::size_t p, const PathIndex& path, double spacing,
                   double ground_radius, SurfaceSamples& out) {
  const GroundHeightfield& g = world.grounds[p];
  const int per_cell = std::max(1, static_cast<int>(std::ceil(g.cell_size() / spacing)));
  const double step = g.cell_size() / per_cell;
  for (int iy = 0; iy < g.cells_y(); ++iy) {
    for (int ix = 0; ix < g.cells_x(); ++ix) {
      if (!g.cell_present(ix, iy)) continue;
      Footprint cell;
      cell.center = g.origin_xy() + g.cell_size() * Eigen::Vector2d(ix + 0.5, iy + 0.5);
      cell.half_size = Eigen::Vector2d::Constant(0.5 * g.cell_size());
      if (path.distance_to_path(cell, ground_radius + 1.0) > ground_radius) continue;
      for (int a = 0; a < per_cell; ++a) {
        for (int b = 0; b < per_cell; ++b) {
          const Eigen::Vector2d xy = g.origin_xy() + Eigen::Vector2d(ix * g.cell_size() + (a + 0.5) * step,
                                                                     iy * g.cell_size() + (b + 0.5) * step);
          const double z = *g.height_at(xy.x(), xy.y());
          if (!lowest_at(world, p, xy, z)) continue;
          out.points.emplace_back(xy.x(), xy.y(), z);
          out.labels.push_back(SurfaceLabel::ground);
        }
      }
    }
  }
}

}  // namespace

SurfaceSamples sample_surface(const World& world, const io::Poses& T_world_lidar, double spacing,
                              double ground_radius) {
  SurfaceSamples out;
  out.spacing = spacing;
  out.ground_radius = ground_radius;
  for (const Patch& patch : obstacle_patches(world)) {
    sample_patch(patch, spacing, [&](const Eigen::Vector3d& q) {
      const std::optional<double> ground = lowest_ground_at(world.grounds, q.x(), q.y());
      if (ground && q.z() < *ground) return;
      if (patch.label == SurfaceLabel::trunk && inside_a_crown(q, world)) return;
      out.points.push_back(q);
      out.labels.push_back(patch.label);
    });
  }
  const PathIndex path(sample_path(T_world_lidar, 1.0, 0.0), 10.0);
  for (std::size_t p = 0; p < world.grounds.size(); ++p)
    sample_ground(world, p, path, spacing, ground_radius, out);
  return out;
}

void write_surface_ply(const std::string& path, const SurfaceSamples& samples) {
  std::ostringstream file;  // written whole, atomically, at the end
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\n"
         << "comment topomap simulate: world surface samples, world frame = lidar frame of the first pose\n"
         << "comment spacing " << samples.spacing << " m; ground within " << samples.ground_radius
         << " m of the path\n"
         << "comment label 0 ground 1 building 2 pole 3 trunk 4 crown 5 car\n"
         << "element vertex " << samples.points.size() << "\n"
         << "property float x\nproperty float y\nproperty float z\nproperty uchar label\nend_header\n";
  file << header.str();
  std::vector<char> record(13);
  for (std::size_t i = 0; i < samples.points.size(); ++i) {
    // x86 and ARM Linux are little-endian, as the header declares.
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<float>(samples.points[i][k]);
      std::memcpy(record.data() + 4 * k, &v, 4);
    }
    record[12] = static_cast<char>(samples.labels[i]);
    file.write(record.data(), static_cast<std::streamsize>(record.size()));
  }
  io::write_file_atomically(path, file.str());
}

}  // namespace topomap::simulate
