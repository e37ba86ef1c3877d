#pragma once
/// \file
/// Colours of the map views: one distinct, deterministic colour per polytope, and the trajectories'.

#include <cmath>
#include <cstdio>
#include <string>

#include "mapping/model/map_polytope.hpp"

namespace topomap::mapping {

struct Rgb {
  int r = 0, g = 0, b = 0;
  std::string hex() const {
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", r, g, b);
    return text;
  }
};

constexpr Rgb kTrajectory{200, 20, 20};          ///< optimised poses (after loop closure)
constexpr Rgb kOdometryTrajectory{31, 95, 191};  ///< odometry poses (before loop closure)
constexpr Rgb kGroundTruth{20, 150, 60};         ///< ground-truth trajectory
constexpr Rgb kLoopEdge{170, 0, 170};            ///< loop-closure edges between keyframes
constexpr Rgb kCorrection{120, 120, 120};        ///< odometry to optimised position of a keyframe

/// Hues stepped by the golden angle, so that neighbouring ids differ clearly; saturation 0.55, value 0.9.
inline Rgb polytope_colour(PolytopeId id) {
  const double hue = std::fmod(static_cast<double>(id) * 0.618033988749895, 1.0) * 6.0;
  const double s = 0.55, v = 0.9, c = v * s, x = c * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  const auto byte = [m](double u) { return static_cast<int>(std::lround(255.0 * (u + m))); };
  return {byte(r), byte(g), byte(b)};
}

}  // namespace topomap::mapping
