// The SVG top view: polytope footprints and trajectory, before and after deformation side by side, both
// trajectories overlaid (zoomed on the largest correction), a legend and a title saying which poses.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/atomic_file.hpp"
#include "mapping/export/map_export.hpp"
#include "mapping/export/map_export_svg_layers.hpp"
#include "mapping/export/map_export_svg_writer.hpp"

namespace topomap::mapping {

namespace {

using top_view::Panel;
using top_view::PixelFrame;
using top_view::Polygon2;

/// Convex hull, counter-clockwise (Andrew's monotone chain).
Polygon2 convex_hull_2d(Polygon2 p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  if (p.size() < 3) return p;
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  Polygon2 hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

Panel make_panel(const TopoMap& map, PoseSet poses, const std::string& title, const TopViewOptions& options,
                 ExportStats& stats) {
  Panel panel;
  panel.title = title;
  panel.poses = poses;
  for (const MapPolytope& polytope : map.polytopes) {
    const HalfspaceMesh mesh = polytope_mesh(map, polytope, poses);
    if (!mesh.ok) {
      ++stats.polytopes_skipped;
      stats.skipped.push_back(title + ": polytope " + std::to_string(polytope.id) + ": " + mesh.problem);
      continue;
    }
    ++stats.polytopes_drawn;
    Polygon2 projected;
    for (const Eigen::Vector3d& v : mesh.vertices) projected.push_back(v.head<2>());
    panel.footprints.emplace_back(polytope.id, convex_hull_2d(projected));
  }
  for (const Keyframe& kf : map.keyframes)
    panel.trajectory.push_back(keyframe_pose(kf, poses).translation().head<2>());
  if (options.ground_truth && !map.keyframes.empty()) {
    // At the keyframes' frames, so that the line compares chord for chord with the trajectory's.
    const io::Poses& truth = options.ground_truth->T_world_lidar;
    const Eigen::Isometry3d T_map_truth = truth_in_map(map, *options.ground_truth, poses);
    for (const Keyframe& kf : map.keyframes)
      panel.truth.push_back((T_map_truth * truth.at(kf.frame_index).translation()).head<2>());
  }
  return panel;
}

void grow(Eigen::Vector2d& low, Eigen::Vector2d& high, const Polygon2& points) {
  for (const Eigen::Vector2d& w : points) low = low.cwiseMin(w), high = high.cwiseMax(w);
}

/// The overlay's window: centred on the keyframe moved most by the optimisation, large enough that the
/// move is at least a tenth of the panel, never larger than the map panels' extent. `zoom` is how much
/// larger it shows things than the map panels.
struct OverlayWindow {
  Eigen::Vector2d low, high;
  double zoom = 1.0;
  KeyframeId keyframe = 0;
  double correction_m = 0.0;
};

OverlayWindow overlay_window(const Panel& before, const Panel& after, const Eigen::Vector2d& low,
                             const Eigen::Vector2d& high) {
  constexpr double kCorrectionShare = 0.1;  // the correction spans at least this part of the window
  constexpr double kSmallestWindow = 1.0;   // metres: a window side, so that millimetres are not blown up
  OverlayWindow window;
  for (std::size_t k = 0; k < before.trajectory.size(); ++k) {
    const double d = (after.trajectory[k] - before.trajectory[k]).norm();
    if (d > window.correction_m) window.correction_m = d, window.keyframe = static_cast<KeyframeId>(k);
  }
  const Eigen::Vector2d extent = high - low;
  const double side = std::max(window.correction_m / kCorrectionShare, kSmallestWindow);
  constexpr double kNoCorrection = 1e-9;  // metres: the poses differ in rotation only; nothing to zoom on
  if (before.trajectory.empty() || window.correction_m < kNoCorrection || side >= extent.maxCoeff()) {
    window.low = low, window.high = high;
    return window;
  }
  window.zoom = extent.maxCoeff() / side;
  const Eigen::Vector2d half = extent / window.zoom / 2.0;  // the map panels' aspect
  const Eigen::Vector2d centre =
      (before.trajectory[window.keyframe] + after.trajectory[window.keyframe]) / 2.0;
  window.low = centre - half, window.high = centre + half;
  return window;
}

PixelFrame frame_of(const Eigen::Vector2d& origin, const Eigen::Vector2d& low, const Eigen::Vector2d& high,
                    double scale) {
  PixelFrame frame;
  frame.origin = origin;
  frame.low = low;
  frame.high_y = high.y();
  frame.scale = scale;
  frame.width = (high.x() - low.x()) * scale;
  frame.height = (high.y() - low.y()) * scale;
  return frame;
}

}  // namespace

std::string svg_document(const TopoMap& map, ExportStats& stats, const TopViewOptions& options) {
  std::vector<Panel> panels;
  stats.side_by_side = poses_differ(map);
  stats.ground_truth_drawn = options.ground_truth != nullptr && !map.keyframes.empty();
  if (stats.side_by_side)
    panels.push_back(make_panel(map, PoseSet::odometry, "before: odometry poses", options, stats));
  panels.push_back(make_panel(
      map, PoseSet::optimised,
      stats.side_by_side ? "after: optimised poses" : "map: optimised = odometry poses", options, stats));

  Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300), high = Eigen::Vector2d::Constant(-1e300);
  for (const Panel& panel : panels) {
    for (const auto& footprint : panel.footprints) grow(low, high, footprint.second);
    grow(low, high, panel.trajectory);
    grow(low, high, panel.truth);
  }
  if (!(low.x() <= high.x())) low = high = Eigen::Vector2d::Zero();
  const Eigen::Vector2d centre = (low + high) / 2.0;
  const Eigen::Vector2d extent = (high - low).cwiseMax(Eigen::Vector2d::Constant(1.0));
  low = centre - extent / 2.0, high = centre + extent / 2.0;
  // Pixels: one panel up to 1000 x 800; three (before, after, overlay) up to 560 x 640 each.
  const double max_width = panels.size() == 1 ? 1000.0 : 560.0,
               max_height = panels.size() == 1 ? 800.0 : 640.0;
  const double scale = std::min(max_width / extent.x(), max_height / extent.y());
  constexpr double kMargin = 40.0, kTop = 96.0, kFooter = 56.0;
  std::vector<PixelFrame> frames;
  for (std::size_t i = 0; i < panels.size(); ++i)
    frames.push_back(frame_of({kMargin + static_cast<double>(i) * (extent.x() * scale + kMargin), kTop}, low,
                              high, scale));

  OverlayWindow window;
  if (stats.side_by_side) {
    window = overlay_window(panels[0], panels[1], low, high);
    stats.overlay_zoom = window.zoom;
    stats.overlay_keyframe = window.keyframe;
    stats.largest_correction_m = window.correction_m;
    frames.push_back(frame_of({kMargin + 2.0 * (extent.x() * scale + kMargin), kTop}, window.low, window.high,
                              scale * window.zoom));
  }
  const double legend_x = frames.back().origin.x() + frames.back().width + kMargin;

  std::ostringstream body;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const bool after = i + 1 == panels.size();
    top_view::draw_map_panel(body, frames[i], panels[i], after ? kTrajectory : kOdometryTrajectory, options,
                             stats);
  }
  if (stats.side_by_side) {
    Panel overlay = panels[1];
    overlay.title = "both overlaid" +
                    (window.zoom > 1.0 ? ", " + svg::fixed(window.zoom, 1) + "x around keyframe " +
                                             std::to_string(window.keyframe)
                                       : std::string()) +
                    " (moved most: " + svg::fixed(window.correction_m, 2) + " m)";
    top_view::draw_overlay_panel(body, frames.back(), panels[0], overlay, options, window.keyframe, stats);
  }
  const double legend_height = top_view::draw_legend(body, {legend_x, kTop}, map, options, stats);

  const int width = static_cast<int>(std::ceil(legend_x + top_view::kLegendWidth + kMargin));
  const int height =
      static_cast<int>(std::ceil(kTop + std::max(frames[0].height + kFooter, legend_height + kMargin)));
  std::ostringstream out;
  out << svg::open(width, height);
  out << svg::text(kMargin, 26, options.map_name + ": top view, x right, y up, metres",
                   "class=\"title\" font-size=\"18\"");
  std::string poses = stats.side_by_side
                          ? "left: the map under the odometry poses (before loop closure); middle: under the "
                            "optimised poses (after); right: both trajectories"
                          : "odometry and optimised poses are the same";
  out << svg::text(kMargin, 48, poses, "class=\"subtitle\" font-size=\"13\"");
  const std::string truth =
      options.ground_truth
          ? "ground truth: " + options.ground_truth->file + " (" + options.ground_truth->note + ")"
          : "no ground truth" + (options.no_ground_truth.empty() ? "" : ": " + options.no_ground_truth);
  const std::string loops =
      options.loops ? "loop closures from " + options.loops_source : options.loops_source;
  out << svg::text(kMargin, 66, truth + "; " + (loops.empty() ? "loop closures unknown" : loops),
                   "class=\"subtitle\" font-size=\"12\" fill=\"#444\"");
  out << body.str() << "</svg>\n";
  return out.str();
}

ExportStats write_svg(const TopoMap& map, const std::string& path, const TopViewOptions& options) {
  ExportStats stats;
  io::write_file_atomically(path, svg_document(map, stats, options));
  return stats;
}

}  // namespace topomap::mapping
