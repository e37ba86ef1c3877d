// The SVG top view: polytope footprints and trajectory, before and after deformation side by side.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/atomic_file.hpp"
#include "mapping/export/map_export.hpp"
#include "mapping/export/map_export_colour.hpp"

namespace topomap::mapping {

namespace {

using Polygon2 = std::vector<Eigen::Vector2d>;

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

struct Panel {
  std::string title;
  std::vector<std::pair<PolytopeId, Polygon2>> footprints;
  Polygon2 trajectory;
};

Panel make_panel(const TopoMap& map, PoseSet poses, const std::string& title, ExportStats& stats) {
  Panel panel;
  panel.title = title;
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
  return panel;
}

/// World (x, y) to pixels: one scale for all panels, panel i shifted right, y up.
struct View {
  Eigen::Vector2d low, high;
  double scale = 1.0, panel_width = 0.0, panel_height = 0.0;
  static constexpr double kMargin = 40.0, kTitle = 36.0, kFooter = 48.0;
  Eigen::Vector2d pixel(int panel, const Eigen::Vector2d& w) const {
    return {kMargin + panel * (panel_width + kMargin) + (w.x() - low.x()) * scale,
            kTitle + kMargin / 2 + (high.y() - w.y()) * scale};
  }
};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

std::string points_attribute(const View& view, int panel, const Polygon2& polygon) {
  std::string text;
  for (const Eigen::Vector2d& w : polygon) {
    const Eigen::Vector2d p = view.pixel(panel, w);
    text += (text.empty() ? "" : " ") + number(p.x()) + "," + number(p.y());
  }
  return text;
}

void draw_panel(std::ostream& out, const View& view, int index, const Panel& panel) {
  const double left = View::kMargin + index * (view.panel_width + View::kMargin);
  out << "<text x=\"" << number(left) << "\" y=\"26\" font-family=\"sans-serif\" font-size=\"18\">"
      << panel.title << "</text>\n";
  for (const auto& [id, polygon] : panel.footprints) {
    const std::string colour = polytope_colour(id).hex();
    out << "<polygon points=\"" << points_attribute(view, index, polygon) << "\" fill=\"" << colour
        << "\" fill-opacity=\"0.35\" stroke=\"" << colour << "\" stroke-width=\"1\"/>\n";
  }
  out << "<polyline points=\"" << points_attribute(view, index, panel.trajectory)
      << "\" fill=\"none\" stroke=\"" << kTrajectory.hex() << "\" stroke-width=\"1.5\"/>\n";
  for (const Eigen::Vector2d& w : panel.trajectory) {
    const Eigen::Vector2d p = view.pixel(index, w);
    out << "<circle cx=\"" << number(p.x()) << "\" cy=\"" << number(p.y()) << "\" r=\"2\" fill=\""
        << kTrajectory.hex() << "\"/>\n";
  }
  // Scale bar: a round length near a fifth of the panel.
  const double target = view.panel_width / view.scale / 5.0;
  const double unit = std::pow(10.0, std::floor(std::log10(target)));
  const double length = target >= 5 * unit ? 5 * unit : target >= 2 * unit ? 2 * unit : unit;
  const double y = View::kTitle + View::kMargin / 2 + view.panel_height + 24;
  out << "<line x1=\"" << number(left) << "\" y1=\"" << number(y) << "\" x2=\""
      << number(left + length * view.scale) << "\" y2=\"" << number(y)
      << "\" stroke=\"black\" stroke-width=\"3\"/>\n<text x=\"" << number(left) << "\" y=\"" << number(y + 18)
      << "\" font-family=\"sans-serif\" font-size=\"13\">" << number(length) << " m</text>\n";
}

}  // namespace

std::string svg_document(const TopoMap& map, ExportStats& stats) {
  std::vector<Panel> panels;
  stats.side_by_side = poses_differ(map);
  if (stats.side_by_side)
    panels.push_back(make_panel(map, PoseSet::odometry, "before: odometry poses", stats));
  panels.push_back(
      make_panel(map, PoseSet::optimised, stats.side_by_side ? "after: optimised poses" : "map", stats));

  View view;
  view.low = Eigen::Vector2d::Constant(1e300);
  view.high = Eigen::Vector2d::Constant(-1e300);
  for (const Panel& panel : panels) {
    for (const auto& footprint : panel.footprints)
      for (const Eigen::Vector2d& w : footprint.second)
        view.low = view.low.cwiseMin(w), view.high = view.high.cwiseMax(w);
    for (const Eigen::Vector2d& w : panel.trajectory)
      view.low = view.low.cwiseMin(w), view.high = view.high.cwiseMax(w);
  }
  if (!(view.low.x() <= view.high.x())) view.low = view.high = Eigen::Vector2d::Zero();
  const Eigen::Vector2d extent = (view.high - view.low).cwiseMax(Eigen::Vector2d::Constant(1.0));
  const double max_width = panels.size() == 1 ? 1000.0 : 700.0, max_height = 800.0;
  view.scale = std::min(max_width / extent.x(), max_height / extent.y());
  view.panel_width = extent.x() * view.scale;
  view.panel_height = extent.y() * view.scale;
  const double width = View::kMargin + panels.size() * (view.panel_width + View::kMargin);
  const double height = View::kTitle + View::kMargin / 2 + view.panel_height + View::kFooter;

  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << number(width) << "\" height=\"" << number(height) << "\" viewBox=\"0 0 " << number(width) << " "
      << number(height) << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) draw_panel(out, view, static_cast<int>(i), panels[i]);
  out << "</svg>\n";
  return out.str();
}

ExportStats write_svg(const TopoMap& map, const std::string& path) {
  ExportStats stats;
  io::write_file_atomically(path, svg_document(map, stats));
  return stats;
}

}  // namespace topomap::mapping
