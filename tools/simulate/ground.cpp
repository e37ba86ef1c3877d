#include "tools/simulate/ground.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace topomap::simulate {

GroundHeightfield::GroundHeightfield(const Eigen::Vector2d& origin_xy, double cell_size, int nx, int ny)
    : origin_(origin_xy),
      cell_(cell_size),
      nx_(nx),
      ny_(ny),
      heights_(static_cast<std::size_t>(nx + 1) * (ny + 1), 0.0),
      present_(static_cast<std::size_t>(nx) * ny, 0) {}

Eigen::Vector3d GroundHeightfield::vertex(int ix, int iy) const {
  return {origin_.x() + ix * cell_, origin_.y() + iy * cell_, vertex_height(ix, iy)};
}

std::optional<double> GroundHeightfield::height_at(double x, double y) const {
  const double gx = (x - origin_.x()) / cell_;
  const double gy = (y - origin_.y()) / cell_;
  if (!(gx >= 0.0 && gy >= 0.0 && gx <= nx_ && gy <= ny_)) return std::nullopt;
  const int ix = std::min(static_cast<int>(gx), nx_ - 1);
  const int iy = std::min(static_cast<int>(gy), ny_ - 1);
  if (!cell_present(ix, iy)) return std::nullopt;
  const double u = gx - ix;
  const double v = gy - iy;
  const double h00 = vertex_height(ix, iy);
  const double h11 = vertex_height(ix + 1, iy + 1);
  // Below the diagonal (u >= v) the triangle is (00, 10, 11), above it (00, 11, 01).
  if (u >= v) return h00 + u * (vertex_height(ix + 1, iy) - h00) + v * (h11 - vertex_height(ix + 1, iy));
  return h00 + v * (vertex_height(ix, iy + 1) - h00) + u * (h11 - vertex_height(ix, iy + 1));
}

namespace {

struct VertexEstimate {
  double height = 0.0;
  double nearest_distance = std::numeric_limits<double>::infinity();  ///< to the nearest ground point
};

VertexEstimate estimate_vertex(const Eigen::Vector2d& xy, const std::vector<Eigen::Vector3d>& ground_points,
                               double smoothing) {
  VertexEstimate estimate;
  double nearest2 = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& g : ground_points)
    nearest2 = std::min(nearest2, (g.head<2>() - xy).squaredNorm());
  estimate.nearest_distance = std::sqrt(nearest2);
  // Narrow near the path, so that the ground stays the sensor height below every pose even where two passes
  // of a loop disagree in height; wider away from it, so that the gaps between streets are smooth.
  const double sigma = std::max(smoothing, 0.5 * estimate.nearest_distance);
  const double cutoff2 = 9.0 * sigma * sigma;
  double weight_sum = 0.0;
  double weighted_z = 0.0;
  for (const Eigen::Vector3d& g : ground_points) {
    const double d2 = (g.head<2>() - xy).squaredNorm();
    if (d2 >= cutoff2) continue;
    const double w = std::exp(-0.5 * d2 / (sigma * sigma));
    weight_sum += w;
    weighted_z += w * g.z();
  }
  estimate.height = weighted_z / weight_sum;  // the nearest point is always within the cutoff
  return estimate;
}

}  // namespace

GroundHeightfield ground_under_trajectory(const std::vector<Eigen::Vector3d>& ground_points,
                                          const std::vector<Eigen::Vector3d>& cover_points, double radius,
                                          double cell_size, double smoothing) {
  if (ground_points.empty() || cover_points.empty())
    throw std::invalid_argument("ground_under_trajectory: no trajectory points");
  Eigen::Vector2d lo = cover_points.front().head<2>();
  Eigen::Vector2d hi = lo;
  for (const Eigen::Vector3d& g : cover_points) {
    lo = lo.cwiseMin(g.head<2>());
    hi = hi.cwiseMax(g.head<2>());
  }
  const Eigen::Vector2d origin = ((lo.array() - radius) / cell_size).floor().matrix() * cell_size;
  const int nx = static_cast<int>(std::ceil((hi.x() + radius - origin.x()) / cell_size));
  const int ny = static_cast<int>(std::ceil((hi.y() + radius - origin.y()) / cell_size));
  GroundHeightfield ground(origin, cell_size, nx, ny);

  std::vector<double> nearest(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int iy = 0; iy <= ny; ++iy) {
    for (int ix = 0; ix <= nx; ++ix) {
      const Eigen::Vector2d xy = origin + cell_size * Eigen::Vector2d(ix, iy);
      const VertexEstimate estimate = estimate_vertex(xy, ground_points, smoothing);
      ground.set_vertex_height(ix, iy, estimate.height);
      double cover2 = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& c : cover_points)
        cover2 = std::min(cover2, (c.head<2>() - xy).squaredNorm());
      nearest[static_cast<std::size_t>(iy) * (nx + 1) + ix] = std::sqrt(cover2);
    }
  }
  // A cell is ground when any corner is within the radius: the covered area is then a superset of the disc.
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const auto at = [&](int dx, int dy) {
        return nearest[static_cast<std::size_t>(iy + dy) * (nx + 1) + ix + dx];
      };
      const double d = std::min(std::min(at(0, 0), at(1, 0)), std::min(at(0, 1), at(1, 1)));
      ground.set_cell_present(ix, iy, d <= radius);
    }
  }
  return ground;
}

}  // namespace topomap::simulate
