// The layers of the SVG top view: map panels, the overlay panel and the legend.
#include "mapping/export/map_export_svg_layers.hpp"

#include <algorithm>
#include <cmath>

#include "mapping/export/map_export_svg_writer.hpp"

namespace topomap::mapping::top_view {

namespace {

/// Polytope id labels: font size (px) and the box a label is taken to fill, per character and high,
/// generous for a sans-serif digit so that two accepted boxes never overlap on screen.
constexpr double kIdFont = 10.0, kIdCharWidth = 6.5, kIdHeight = 11.0;

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

double polygon_area(const Polygon2& p) {
  double twice = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d &a = p[k], &b = p[(k + 1) % p.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(twice) / 2.0;
}

std::vector<Eigen::Vector2d> to_pixels(const PixelFrame& frame, const Polygon2& world) {
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(world.size());
  for (const Eigen::Vector2d& w : world) pixels.push_back(frame.pixel(w));
  return pixels;
}

std::string line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& attributes) {
  return "<line x1=\"" + svg::px(a.x()) + "\" y1=\"" + svg::px(a.y()) + "\" x2=\"" + svg::px(b.x()) +
         "\" y2=\"" + svg::px(b.y()) + "\" " + attributes + "/>\n";
}

std::string circle(const Eigen::Vector2d& c, double r, const std::string& attributes) {
  return "<circle cx=\"" + svg::px(c.x()) + "\" cy=\"" + svg::px(c.y()) + "\" r=\"" + svg::px(r) + "\" " +
         attributes + "/>\n";
}

/// Ids at the footprints' vertex means, largest footprints first; a label that would overlap one
/// already written, or leave the panel, is left out. Returns how many were written.
std::size_t draw_ids(std::ostream& out, const PixelFrame& frame, const Panel& panel) {
  std::vector<std::size_t> order(panel.footprints.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::vector<double> area(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) area[k] = polygon_area(panel.footprints[k].second);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
  std::vector<Box> placed;
  for (const std::size_t k : order) {
    const auto& [id, polygon] = panel.footprints[k];
    if (polygon.empty()) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& w : polygon) mean += w;
    const Eigen::Vector2d c = frame.pixel(mean / static_cast<double>(polygon.size()));
    const std::string label = std::to_string(id);
    const double half = kIdCharWidth * static_cast<double>(label.size()) / 2.0;
    const Box box{c.x() - half, c.y() - kIdHeight / 2, c.x() + half, c.y() + kIdHeight / 2};
    if (box.x0 < frame.origin.x() || box.x1 > frame.origin.x() + frame.width || box.y0 < frame.origin.y() ||
        box.y1 > frame.origin.y() + frame.height)
      continue;
    if (std::any_of(placed.begin(), placed.end(), [&](const Box& b) { return b.overlaps(box); })) continue;
    placed.push_back(box);
    out << svg::text(c.x(), c.y() + kIdFont * 0.35, label,
                     "class=\"polytope-id\" font-size=\"10\" text-anchor=\"middle\" fill=\"#222\" "
                     "stroke=\"white\" stroke-width=\"2.5\" paint-order=\"stroke\"");
  }
  return placed.size();
}

void draw_truth(std::ostream& out, const PixelFrame& frame, const Polygon2& truth) {
  if (truth.empty()) return;
  out << "<polyline class=\"ground-truth\" points=\"" << svg::points(to_pixels(frame, truth))
      << "\" fill=\"none\" stroke=\"" << kGroundTruth.hex()
      << "\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\"/>\n";
}

void draw_trajectory(std::ostream& out, const PixelFrame& frame, const Polygon2& trajectory,
                     const Rgb& colour, bool dots) {
  const std::vector<Eigen::Vector2d> pixels = to_pixels(frame, trajectory);
  out << "<polyline class=\"trajectory\" points=\"" << svg::points(pixels) << "\" fill=\"none\" stroke=\""
      << colour.hex() << "\" stroke-width=\"1.5\"/>\n";
  if (!dots) return;
  for (const Eigen::Vector2d& p : pixels)
    out << circle(p, 2, "class=\"keyframe\" fill=\"" + colour.hex() + "\"");
}

/// Each loop closure as an arc from the old keyframe to the new one, bulging to its left by a quarter of
/// its length and at least kLoopBulge pixels, so that a loop between two keyframes drawn at the same
/// place (the revisit, after optimisation) is still seen.
std::size_t draw_loops(std::ostream& out, const PixelFrame& frame, const Polygon2& trajectory,
                       const TopViewOptions& options) {
  constexpr double kLoopBulge = 14.0;  // pixels
  if (!options.loops) return 0;
  for (const auto& [old_keyframe, new_keyframe] : *options.loops) {
    const Eigen::Vector2d a = frame.pixel(trajectory.at(old_keyframe)),
                          b = frame.pixel(trajectory.at(new_keyframe));
    const Eigen::Vector2d d = b - a;
    const Eigen::Vector2d left =
        d.norm() > 1e-9 ? Eigen::Vector2d(d.y(), -d.x()).normalized() : Eigen::Vector2d(0, -1);
    const Eigen::Vector2d control = (a + b) / 2 + left * std::max(0.25 * d.norm(), kLoopBulge) * 2;
    out << "<path class=\"loop-edge\" data-keyframes=\"" << old_keyframe << " " << new_keyframe << "\" d=\"M"
        << svg::px(a.x()) << "," << svg::px(a.y()) << " Q" << svg::px(control.x()) << ","
        << svg::px(control.y()) << " " << svg::px(b.x()) << "," << svg::px(b.y())
        << "\" fill=\"none\" stroke=\"" << kLoopEdge.hex()
        << "\" stroke-width=\"1.5\" stroke-opacity=\"0.85\"/>\n";
  }
  return options.loops->size();
}

void draw_start(std::ostream& out, const PixelFrame& frame, const Polygon2& trajectory) {
  if (trajectory.empty()) return;
  const Eigen::Vector2d p = frame.pixel(trajectory.front());
  out << "<g class=\"start\">" << circle(p, 6, "fill=\"none\" stroke=\"black\" stroke-width=\"2\"")
      << svg::text(p.x() + 8, p.y() - 8, "start", "font-size=\"12\" font-weight=\"bold\"") << "</g>\n";
}

/// A round length near a fifth of the panel, drawn under it.
void draw_scale_bar(std::ostream& out, const PixelFrame& frame) {
  const double target = frame.width / frame.scale / 5.0;
  const double unit = std::pow(10.0, std::floor(std::log10(target)));
  const double length = target >= 5 * unit ? 5 * unit : target >= 2 * unit ? 2 * unit : unit;
  const Eigen::Vector2d a = frame.origin + Eigen::Vector2d(0, frame.height + 24);
  out << line(a, a + Eigen::Vector2d(length * frame.scale, 0), "stroke=\"black\" stroke-width=\"3\"")
      << svg::text(a.x(), a.y() + 18, svg::fixed(length, length < 1 ? 2 : 0) + " m", "font-size=\"13\"");
}

void draw_title(std::ostream& out, const PixelFrame& frame, const std::string& title) {
  out << svg::text(frame.origin.x(), frame.origin.y() - 10, title, "class=\"panel-title\" font-size=\"15\"");
}

}  // namespace

void draw_map_panel(std::ostream& out, const PixelFrame& frame, const Panel& panel, const Rgb& colour,
                    const TopViewOptions& options, ExportStats& stats) {
  out << "<g class=\"panel\" data-poses=\"" << (panel.poses == PoseSet::odometry ? "odometry" : "optimised")
      << "\">\n";
  draw_title(out, frame, panel.title);
  for (const auto& [id, polygon] : panel.footprints) {
    const std::string c = polytope_colour(id).hex();
    out << "<polygon class=\"footprint\" data-id=\"" << id << "\" points=\""
        << svg::points(to_pixels(frame, polygon)) << "\" fill=\"" << c << "\" fill-opacity=\"0.35\" stroke=\""
        << c << "\" stroke-width=\"1\"/>\n";
  }
  draw_truth(out, frame, panel.truth);
  draw_trajectory(out, frame, panel.trajectory, colour, true);
  stats.loop_edges_drawn += draw_loops(out, frame, panel.trajectory, options);
  draw_start(out, frame, panel.trajectory);
  stats.ids_labelled = draw_ids(out, frame, panel);  // on top, so that nothing hides them
  draw_scale_bar(out, frame);
  out << "</g>\n";
}

void draw_overlay_panel(std::ostream& out, const PixelFrame& frame, const Panel& before, const Panel& after,
                        const TopViewOptions& options, KeyframeId focus, ExportStats& stats) {
  out << "<g class=\"panel\" data-poses=\"both\">\n";
  draw_title(out, frame, after.title);
  out << "<clipPath id=\"overlay-clip\"><rect x=\"" << svg::px(frame.origin.x()) << "\" y=\""
      << svg::px(frame.origin.y()) << "\" width=\"" << svg::px(frame.width) << "\" height=\""
      << svg::px(frame.height) << "\"/></clipPath>\n<rect x=\"" << svg::px(frame.origin.x()) << "\" y=\""
      << svg::px(frame.origin.y()) << "\" width=\"" << svg::px(frame.width) << "\" height=\""
      << svg::px(frame.height)
      << "\" fill=\"none\" stroke=\"#999\"/>\n<g clip-path=\"url(#overlay-clip)\">\n";
  draw_truth(out, frame, after.truth);
  for (std::size_t k = 0; k < before.trajectory.size() && k < after.trajectory.size(); ++k) {
    out << line(frame.pixel(before.trajectory[k]), frame.pixel(after.trajectory[k]),
                "class=\"correction\" stroke=\"" + kCorrection.hex() + "\" stroke-width=\"0.8\"");
  }
  draw_trajectory(out, frame, before.trajectory, kOdometryTrajectory, true);
  draw_trajectory(out, frame, after.trajectory, kTrajectory, true);
  stats.loop_edges_drawn += draw_loops(out, frame, after.trajectory, options);
  draw_start(out, frame, after.trajectory);
  if (focus < after.trajectory.size()) {
    const Eigen::Vector2d middle =
        (frame.pixel(before.trajectory[focus]) + frame.pixel(after.trajectory[focus])) / 2;
    const double r =
        (frame.pixel(before.trajectory[focus]) - frame.pixel(after.trajectory[focus])).norm() / 2 + 8;
    out << circle(middle, r, "class=\"focus\" fill=\"none\" stroke=\"black\" stroke-dasharray=\"3 3\"");
  }
  out << "</g>\n";
  draw_scale_bar(out, frame);
  out << "</g>\n";
}

double draw_legend(std::ostream& out, const Eigen::Vector2d& corner, const TopoMap& map,
                   const TopViewOptions& options, ExportStats& stats) {
  struct Entry {
    std::string swatch, text;
  };
  const auto stroke = [](const Rgb& c, const std::string& extra) {
    return "<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"" + c.hex() + "\" stroke-width=\"2.5\" " +
           extra + "/>";
  };
  std::vector<Entry> entries;
  if (stats.side_by_side) {
    entries.push_back({stroke(kOdometryTrajectory, ""), "trajectory, odometry poses (before)"});
    entries.push_back({stroke(kTrajectory, ""), "trajectory, optimised poses (after)"});
  } else {
    entries.push_back({stroke(kTrajectory, ""), "trajectory (odometry = optimised poses)"});
  }
  entries.push_back({circle({13, 0}, 2.5, "fill=\"" + kTrajectory.hex() + "\""),
                     "keyframes: " + std::to_string(map.keyframes.size())});
  entries.push_back(
      {circle({13, 0}, 6, "fill=\"none\" stroke=\"black\" stroke-width=\"2\""), "start (keyframe 0)"});
  entries.push_back({stroke(kLoopEdge, ""), options.loops
                                                ? "loop closures: " + std::to_string(options.loops->size())
                                                : "loop closures: unknown"});
  entries.push_back({"<rect x=\"0\" y=\"-6\" width=\"26\" height=\"12\" fill=\"" + polytope_colour(1).hex() +
                         "\" fill-opacity=\"0.35\" stroke=\"" + polytope_colour(1).hex() + "\"/>",
                     "polytopes: " + std::to_string(map.polytopes.size()) + ", ids on " +
                         std::to_string(stats.ids_labelled) + " (no overlapping labels)"});
  if (stats.ground_truth_drawn)
    entries.push_back({stroke(kGroundTruth, "stroke-dasharray=\"6 3\""), "ground truth"});
  if (stats.overlay_zoom > 0)
    entries.push_back({stroke(kCorrection, ""), "correction of a keyframe (overlay)"});
  constexpr double kRow = 22.0, kPad = 10.0;
  const double height = kPad * 2 + 20 + kRow * static_cast<double>(entries.size());
  out << "<g class=\"legend\">\n<rect x=\"" << svg::px(corner.x()) << "\" y=\"" << svg::px(corner.y())
      << "\" width=\"" << svg::px(kLegendWidth) << "\" height=\"" << svg::px(height)
      << "\" fill=\"white\" stroke=\"#999\"/>\n"
      << svg::text(corner.x() + kPad, corner.y() + kPad + 12, "legend",
                   "font-size=\"14\" font-weight=\"bold\"");
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double y = corner.y() + kPad + 20 + kRow * (static_cast<double>(k) + 0.5);
    out << "<g class=\"legend-entry\"><g transform=\"translate(" << svg::px(corner.x() + kPad) << ","
        << svg::px(y) << ")\">" << entries[k].swatch << "</g>"
        << svg::text(corner.x() + kPad + 36, y + 4, entries[k].text, "font-size=\"12\"") << "</g>\n";
  }
  out << "</g>\n";
  stats.legend_entries = entries.size();
  return height;
}

}  // namespace topomap::mapping::top_view
