#pragma once
/// \file
/// Equal azimuth sectors about the z axis, found without trigonometry per point. Which of n sectors a
/// direction falls in is needed for every point of every scan (the observation test of each frame, the
/// place descriptor of each keyframe); atan2 cost more than the rest of those loops together. A
/// pseudo-angle, monotone in the azimuth, is compared with the pseudo-angles of the sector boundaries
/// instead: the same sectors as floor((azimuth - first_boundary) / width), up to the rounding of points
/// within about 1e-15 rad of a boundary.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace topomap::polytope {

class AzimuthSectors {
 public:
  /// The most sectors the lookup resolves exactly (see kCellsPerUnit).
  static constexpr int kMaxSectors = 3000;

  /// `count` sectors of 2 pi / count radians each, sector 0 starting at `first_boundary_rad` (counter-
  /// clockwise seen from +z, from the +x axis towards +y). Throws std::invalid_argument for a count
  /// outside [1, kMaxSectors].
  AzimuthSectors(int count, double first_boundary_rad) {
    if (count < 1 || count > kMaxSectors)
      throw std::invalid_argument("azimuth sectors: " + std::to_string(count) + " sectors, not in [1, " +
                                  std::to_string(kMaxSectors) + "]");
    const double width = 2.0 * kPi / count;
    std::vector<Boundary> boundaries;
    for (int k = 0; k < count; ++k) {
      const double angle = first_boundary_rad + k * width;
      boundaries.push_back({pseudo_angle(std::cos(angle), std::sin(angle)), k});
    }
    std::sort(boundaries.begin(), boundaries.end());
    // Cell c covers pseudo-angles [-2 + c / kCellsPerUnit, -2 + (c + 1) / kCellsPerUnit): its sector at
    // the cell's start, and the first boundary inside it, if any (more than one needs more than
    // kMaxSectors sectors).
    const int cells = 4 * kCellsPerUnit + 1;  // the last one holds pseudo-angle 2 alone
    cells_.resize(static_cast<std::size_t>(cells));
    std::size_t next = 0;                    // the first boundary at or after the current cell's start
    int current = boundaries.back().sector;  // before the smallest boundary: across the +-pi cut
    for (int c = 0; c < cells; ++c) {
      const double start = -2.0 + static_cast<double>(c) / kCellsPerUnit;
      const double end = -2.0 + static_cast<double>(c + 1) / kCellsPerUnit;
      while (next < boundaries.size() && boundaries[next].pseudo <= start)
        current = boundaries[next++].sector;
      Cell& cell = cells_[static_cast<std::size_t>(c)];
      cell.sector = current;
      cell.boundary = kNoBoundary;
      cell.next_sector = current;
      if (next < boundaries.size() && boundaries[next].pseudo < end) {
        cell.boundary = boundaries[next].pseudo;
        cell.next_sector = boundaries[next].sector;
        // A second boundary in the same cell is taken at the cell's end (sectors narrower than a cell).
        while (next < boundaries.size() && boundaries[next].pseudo < end) current = boundaries[next++].sector;
      }
    }
  }

  /// The sector of direction (x, y): the sector whose first boundary is the last one at or before it,
  /// counter-clockwise; (0, 0) is taken as azimuth 0, as atan2(0, 0) is.
  int sector(double x, double y) const {
    const double p = pseudo_angle(x, y);
    const auto c = static_cast<std::size_t>((p + 2.0) * kCellsPerUnit);
    const Cell& cell = cells_[std::min(c, cells_.size() - 1)];
    return p >= cell.boundary ? cell.next_sector : cell.sector;
  }

  /// A number in [-2, 2] that increases with atan2(y, x) over [-pi, pi] (the L1 angle: 0 along +x, 1
  /// along +y, 2 along -x, -1 along -y; 0 for (0, 0)).
  static double pseudo_angle(double x, double y) {
    const double l1 = std::abs(x) + std::abs(y);
    if (!(l1 > 0.0)) return 0.0;
    const double turn = 1.0 - x / l1;
    return std::signbit(y) ? -turn : turn;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  /// Lookup cells per unit of pseudo-angle (a quarter turn). The pseudo-angle grows at least half as fast
  /// as the angle (at the diagonals), so a sector spans at least pi / count units, more than a cell while
  /// count <= kMaxSectors: each cell holds at most one boundary.
  static constexpr int kCellsPerUnit = 1024;
  static constexpr double kNoBoundary = 3.0;  ///< above every pseudo-angle
  struct Boundary {
    double pseudo;
    int sector;
    bool operator<(const Boundary& other) const { return pseudo < other.pseudo; }
  };
  struct Cell {
    double boundary;  ///< pseudo-angle of the boundary inside the cell, or kNoBoundary
    int sector;       ///< below it
    int next_sector;  ///< at or above it
  };
  std::vector<Cell> cells_;
};

}  // namespace topomap::polytope
