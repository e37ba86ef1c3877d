#pragma once
/// \file
/// The ground of the simulated world: a heightfield on a regular x-y grid in the world frame.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace topomap::simulate {

/// Heights at the vertices of a regular grid of square cells; only cells marked present are ground
/// (the rest of the bounding rectangle is empty space). Each cell is meshed as two triangles split along
/// the diagonal from its (ix, iy) vertex to its (ix + 1, iy + 1) vertex, and `height_at` interpolates on
/// exactly those triangles, so it agrees with what the lidar hits. World frame, metres.
class GroundHeightfield {
 public:
  GroundHeightfield() = default;
  /// \param origin_xy world x, y of vertex (0, 0); \param cell_size edge of a cell; nx, ny cells.
  GroundHeightfield(const Eigen::Vector2d& origin_xy, double cell_size, int nx, int ny);

  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  double cell_size() const { return cell_; }
  const Eigen::Vector2d& origin_xy() const { return origin_; }

  double vertex_height(int ix, int iy) const { return heights_[vertex_index(ix, iy)]; }
  void set_vertex_height(int ix, int iy, double z) { heights_[vertex_index(ix, iy)] = z; }
  bool cell_present(int ix, int iy) const { return present_[static_cast<std::size_t>(iy) * nx_ + ix] != 0; }
  void set_cell_present(int ix, int iy, bool present) {
    present_[static_cast<std::size_t>(iy) * nx_ + ix] = present ? 1 : 0;
  }
  /// World position of vertex (ix, iy).
  Eigen::Vector3d vertex(int ix, int iy) const;

  /// Ground height under world (x, y), or nothing outside the present cells.
  std::optional<double> height_at(double x, double y) const;

 private:
  std::size_t vertex_index(int ix, int iy) const { return static_cast<std::size_t>(iy) * (nx_ + 1) + ix; }

  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<double> heights_;
  std::vector<unsigned char> present_;
};

/// Ground beneath a vehicle: `ground_points` are world points directly under the sensor along the
/// trajectory (sensor position minus its mounting height). Vertex heights are a Gaussian-weighted mean
/// of those points' z, with standard deviation max(`smoothing`, half the distance to the nearest point):
/// the ground follows the road closely and is smooth between roads, without steps. Cells farther than
/// `radius` from every point of `cover_points` are left out (the grid spans their bounding box plus
/// `radius`, on a lattice of `cell_size` through the world origin, so that grounds made from different
/// points share their vertices).
GroundHeightfield ground_under_trajectory(const std::vector<Eigen::Vector3d>& ground_points,
                                          const std::vector<Eigen::Vector3d>& cover_points, double radius,
                                          double cell_size, double smoothing);

/// The same with cover_points = ground_points.
inline GroundHeightfield ground_under_trajectory(const std::vector<Eigen::Vector3d>& ground_points,
                                                 double radius, double cell_size, double smoothing) {
  return ground_under_trajectory(ground_points, ground_points, radius, cell_size, smoothing);
}

}  // namespace topomap::simulate
