#pragma once
/// \file
/// The layers of the SVG top view (map_export_svg.cpp lays out the panels): what one panel holds, how
/// world x-y maps to its pixels, and the drawing of map panels, the overlay panel and the legend.
/// Internal to the export.

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "mapping/export/map_export.hpp"
#include "mapping/export/map_export_colour.hpp"

namespace topomap::mapping::top_view {

using Polygon2 = std::vector<Eigen::Vector2d>;

/// One pose set's picture of the map, world x-y in metres.
struct Panel {
  std::string title;
  PoseSet poses = PoseSet::optimised;
  std::vector<std::pair<PolytopeId, Polygon2>> footprints;
  Polygon2 trajectory;  ///< keyframe positions
  Polygon2 truth;       ///< ground-truth positions placed in the map under `poses`; empty without
};

/// World x-y (metres) to pixels: y up, `low` at the panel's left and `high_y` at its top.
struct PixelFrame {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< pixel of the panel's top-left corner
  Eigen::Vector2d low = Eigen::Vector2d::Zero();     ///< world x-y at the panel's left and bottom
  double high_y = 0.0;                               ///< world y at the panel's top
  double scale = 1.0;                                ///< pixels per metre
  double width = 0.0, height = 0.0;                  ///< the panel, pixels
  Eigen::Vector2d pixel(const Eigen::Vector2d& w) const {
    return origin + Eigen::Vector2d((w.x() - low.x()) * scale, (high_y - w.y()) * scale);
  }
};

/// Footprints, ids (stats.ids_labelled is set to the number written), ground truth, trajectory in
/// `colour`, keyframes, loop edges, start and a scale bar.
void draw_map_panel(std::ostream& out, const PixelFrame& frame, const Panel& panel, const Rgb& colour,
                    const TopViewOptions& options, ExportStats& stats);

/// Both trajectories (odometry and optimised), each keyframe's correction, the ground truth and the loop
/// edges under the optimised poses, clipped to `frame`; the corrected keyframe `focus` ringed.
void draw_overlay_panel(std::ostream& out, const PixelFrame& frame, const Panel& before, const Panel& after,
                        const TopViewOptions& options, KeyframeId focus, ExportStats& stats);

/// One legend entry per thing drawn, in a box whose top-left corner is `corner` (pixels); returns its
/// height in pixels.
double draw_legend(std::ostream& out, const Eigen::Vector2d& corner, const TopoMap& map,
                   const TopViewOptions& options, ExportStats& stats);

/// Width of the legend box, pixels.
constexpr double kLegendWidth = 330.0;

}  // namespace topomap::mapping::top_view
