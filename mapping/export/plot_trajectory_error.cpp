#include "mapping/export/plot_trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mapping/export/map_export_colour.hpp"
#include "mapping/export/map_export_svg_writer.hpp"

namespace topomap::mapping {

TrajectoryErrors trajectory_errors(const TopoMap& map, const GroundTruth& truth) {
  TrajectoryErrors out;
  if (map.keyframes.empty()) return out;
  // T_truth_estimate per pose set: the inverse of the truth placed in the map.
  const Eigen::Isometry3d to_truth_odometry = truth_in_map(map, truth, PoseSet::odometry).inverse();
  const Eigen::Isometry3d to_truth_optimised = truth_in_map(map, truth, PoseSet::optimised).inverse();
  double distance = 0.0, odometry_sum = 0.0, optimised_sum = 0.0;
  Eigen::Vector3d previous = truth.T_world_lidar.at(map.keyframes.front().frame_index).translation();
  for (const Keyframe& k : map.keyframes) {
    const Eigen::Vector3d true_position = truth.T_world_lidar.at(k.frame_index).translation();
    distance += (true_position - previous).norm();
    previous = true_position;
    const double odometry =
        (to_truth_odometry * k.T_world_keyframe_odometry.translation() - true_position).norm();
    const double optimised = (to_truth_optimised * k.T_world_keyframe.translation() - true_position).norm();
    out.distance_m.push_back(distance);
    out.odometry_m.push_back(odometry);
    out.optimised_m.push_back(optimised);
    odometry_sum += odometry * odometry;
    optimised_sum += optimised * optimised;
  }
  const auto n = static_cast<double>(map.keyframes.size());
  out.odometry_rmse_m = std::sqrt(odometry_sum / n);
  out.optimised_rmse_m = std::sqrt(optimised_sum / n);
  return out;
}

namespace {

/// A round tick step (1, 2 or 5 times a power of ten) giving about six ticks over [0, range].
double tick_step(double range) {
  const double rough = range / 6.0;
  const double unit = std::pow(10.0, std::floor(std::log10(rough)));
  return rough >= 5 * unit ? 5 * unit : rough >= 2 * unit ? 2 * unit : unit;
}

/// Decimals that show `step` exactly enough (0 for whole steps).
int decimals_of(double step) {
  return step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
}

}  // namespace

std::string trajectory_error_svg(const TopoMap& map, const GroundTruth& truth, const std::string& map_name,
                                 const LoopPairs* loops, PlotStats& stats) {
  stats.errors = trajectory_errors(map, truth);
  const TrajectoryErrors& e = stats.errors;
  stats.points = e.distance_m.size();
  // Pixels: the plot area inside margins for the title, the tick labels and the axis titles.
  constexpr int kWidth = 900, kHeight = 520;
  constexpr double kLeft = 80, kRight = 24, kTop = 64, kBottom = 64;
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  const double max_x = std::max(e.distance_m.empty() ? 0.0 : e.distance_m.back(), 1e-3);
  double max_y = 0.0;
  for (const double v : e.odometry_m) max_y = std::max(max_y, v);
  for (const double v : e.optimised_m) max_y = std::max(max_y, v);
  max_y = std::max(max_y * 1.05, 1e-3);
  const double step_x = tick_step(max_x), step_y = tick_step(max_y);
  const double top_x = std::ceil(max_x / step_x - 1e-9) * step_x,
               top_y = std::ceil(max_y / step_y - 1e-9) * step_y;
  const auto pixel = [&](double x, double y) {
    return Eigen::Vector2d(kLeft + x / top_x * plot_w, kTop + plot_h - y / top_y * plot_h);
  };

  std::ostringstream out;
  out << svg::open(kWidth, kHeight);
  out << svg::text(kLeft, 24, map_name + ": keyframe position error against ground truth",
                   "class=\"title\" font-size=\"17\"");
  out << svg::text(kLeft, 44,
                   "ground truth " + truth.file + "; each pose set matched to it at the first keyframe",
                   "font-size=\"12\" fill=\"#444\"");
  // Grid, ticks and their labels.
  for (int k = 0; k * step_x <= top_x + 1e-9 * top_x; ++k) {
    const Eigen::Vector2d p = pixel(k * step_x, 0);
    out << "<line x1=\"" << svg::px(p.x()) << "\" y1=\"" << svg::px(kTop) << "\" x2=\"" << svg::px(p.x())
        << "\" y2=\"" << svg::px(kTop + plot_h) << "\" stroke=\"#ddd\"/>\n"
        << svg::text(p.x(), kTop + plot_h + 18, svg::fixed(k * step_x, decimals_of(step_x)),
                     "class=\"tick-x\" font-size=\"12\" text-anchor=\"middle\"");
  }
  for (int k = 0; k * step_y <= top_y + 1e-9 * top_y; ++k) {
    const Eigen::Vector2d p = pixel(0, k * step_y);
    out << "<line x1=\"" << svg::px(kLeft) << "\" y1=\"" << svg::px(p.y()) << "\" x2=\""
        << svg::px(kLeft + plot_w) << "\" y2=\"" << svg::px(p.y()) << "\" stroke=\"#ddd\"/>\n"
        << svg::text(kLeft - 8, p.y() + 4, svg::fixed(k * step_y, decimals_of(step_y)),
                     "class=\"tick-y\" font-size=\"12\" text-anchor=\"end\"");
  }
  out << "<rect x=\"" << svg::px(kLeft) << "\" y=\"" << svg::px(kTop) << "\" width=\"" << svg::px(plot_w)
      << "\" height=\"" << svg::px(plot_h) << "\" fill=\"none\" stroke=\"black\"/>\n";
  out << svg::text(kLeft + plot_w / 2, kHeight - 18, "distance travelled along the ground truth (m)",
                   "class=\"axis-label\" font-size=\"14\" text-anchor=\"middle\"");
  out << "<text class=\"axis-label\" font-size=\"14\" text-anchor=\"middle\" transform=\"translate(22,"
      << svg::px(kTop + plot_h / 2) << ") rotate(-90)\">position error (m)</text>\n";

  if (loops) {
    for (const auto& pair : *loops) {
      const KeyframeId newer = std::max(pair.first, pair.second);
      if (newer >= e.distance_m.size()) continue;
      const double x = pixel(e.distance_m[newer], 0).x();
      out << "<line class=\"loop-mark\" x1=\"" << svg::px(x) << "\" y1=\"" << svg::px(kTop) << "\" x2=\""
          << svg::px(x) << "\" y2=\"" << svg::px(kTop + plot_h) << "\" stroke=\"" << kLoopEdge.hex()
          << "\" stroke-dasharray=\"2 3\"/>\n";
      ++stats.loop_marks;
    }
  }
  struct Curve {
    const char* name;
    const std::vector<double>* values;
    double rmse;
    Rgb colour;
  };
  const Curve curves[] = {{"odometry", &e.odometry_m, e.odometry_rmse_m, kOdometryTrajectory},
                          {"optimised", &e.optimised_m, e.optimised_rmse_m, kTrajectory}};
  // The legend, top left on a white box so that the curves under it do not cross its text.
  const int rows = loops ? 3 : 2;
  std::ostringstream legend;
  legend << "<rect x=\"" << svg::px(kLeft + 4) << "\" y=\"" << svg::px(kTop + 4)
         << "\" width=\"360\" height=\"" << svg::px(20.0 * rows + 8)
         << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#bbb\"/>\n";
  int row = 0;
  for (const Curve& c : curves) {
    std::vector<Eigen::Vector2d> line;
    for (std::size_t k = 0; k < c.values->size(); ++k) line.push_back(pixel(e.distance_m[k], (*c.values)[k]));
    out << "<polyline class=\"series\" data-series=\"" << c.name << "\" points=\"" << svg::points(line)
        << "\" fill=\"none\" stroke=\"" << c.colour.hex() << "\" stroke-width=\"1.8\"/>\n";
    const double y = kTop + 18 + 20 * row++;
    legend << "<g class=\"legend-entry\"><line x1=\"" << svg::px(kLeft + 12) << "\" y1=\"" << svg::px(y - 4)
           << "\" x2=\"" << svg::px(kLeft + 40) << "\" y2=\"" << svg::px(y - 4) << "\" stroke=\""
           << c.colour.hex() << "\" stroke-width=\"2.5\"/>"
           << svg::text(
                  kLeft + 48, y,
                  std::string(c.name) + " poses (ATE: RMSE " + svg::fixed(c.rmse, c.rmse < 1 ? 3 : 2) + " m)",
                  "font-size=\"13\"")
           << "</g>\n";
  }
  if (loops) {
    const double y = kTop + 18 + 20 * row;
    legend << "<g class=\"legend-entry\"><line x1=\"" << svg::px(kLeft + 12) << "\" y1=\"" << svg::px(y - 4)
           << "\" x2=\"" << svg::px(kLeft + 40) << "\" y2=\"" << svg::px(y - 4) << "\" stroke=\""
           << kLoopEdge.hex() << "\" stroke-dasharray=\"2 3\" stroke-width=\"2\"/>"
           << svg::text(kLeft + 48, y,
                        "loop closures: " + std::to_string(loops->size()) + " (at the newer keyframe)",
                        "font-size=\"13\"")
           << "</g>\n";
  }
  out << legend.str() << "</svg>\n";
  return out.str();
}

}  // namespace topomap::mapping
