#include "mapping/pipeline/build_summary.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <locale>
#include <sstream>

namespace topomap::mapping {

std::string rounded(double value, int significant) {
  if (!std::isfinite(value)) return value != value ? "nan" : (value > 0 ? "inf" : "-inf");
  if (value == 0.0) return "0";
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(value))));
  if (exponent >= 9 || exponent < -6) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", significant, value);
    return text;
  }
  // Decimals so that `significant` digits show, none for numbers that already have as many integer digits
  // (4173.6 -> "4174", not "4.17e+03").
  const int decimals = std::max(0, significant - 1 - exponent);
  const double scale = std::pow(10.0, decimals);
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::fixed << std::setprecision(decimals) << std::round(value * scale) / scale;
  std::string text = out.str();
  return text == "-0" ? "0" : text;
}

namespace {

std::size_t count(const nlohmann::json& m, const char* key) {
  return m.contains(key) && m[key].is_number() ? m[key].get<std::size_t>() : 0;
}
double number(const nlohmann::json& m, const char* key) {
  return m.contains(key) && m[key].is_number() ? m[key].get<double>() : 0.0;
}

/// "123 of 100000 (0.123 %)"
std::string fraction(std::size_t part, std::size_t whole) {
  const double percent = whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
  return std::to_string(part) + " of " + std::to_string(whole) + " (" + rounded(percent) + " %)";
}

/// One table row: the label right-aligned in a column, then the text.
std::string row(const std::string& label, const std::string& text) {
  constexpr std::size_t kLabelWidth = 12;
  return std::string(label.size() < kLabelWidth ? kLabelWidth - label.size() : 0, ' ') + label + "  " + text +
         "\n";
}

std::string why_no_ate(const nlohmann::json& m) {
  const auto& source = m.contains("poses_source") ? m["poses_source"] : nlohmann::json::object();
  const std::string kind = source.value("kind", "");
  if (kind == "sequence") return "not computed: the map was built on the sequence's ground truth (poses.txt)";
  if (m.value("interrupted", false)) return "not computed: interrupted";
  return "not computed: no ground truth (the sequence has no poses.txt, or its poses were the odometry)";
}

}  // namespace

std::string build_summary(const nlohmann::json& m, const std::string& out) {
  std::string text;
  const std::size_t unreadable = count(m, "unreadable_frames"), unobserved = count(m, "frames_unobserved"),
                    oom = count(m, "frames_out_of_memory");
  const std::size_t skipped = unreadable + unobserved + oom;
  text += row("frames", std::to_string(count(m, "frames")) + " processed" +
                            (skipped == 0 ? ""
                                          : ", " + std::to_string(skipped) + " skipped (" +
                                                std::to_string(unreadable) + " unreadable, " +
                                                std::to_string(unobserved) + " observed too little, " +
                                                std::to_string(oom) + " too large for memory)"));
  text += row("map", std::to_string(count(m, "keyframes")) + " keyframes, " +
                         std::to_string(count(m, "polytopes")) + " polytopes, " +
                         std::to_string(count(m, "edges")) + " edges between overlapping polytopes");
  text +=
      row("loops", std::to_string(count(m, "loops")) + " closed (" +
                       std::to_string(count(m, "loops_rejected")) + " candidates refused by verification, " +
                       std::to_string(count(m, "loops_rejected_by_solve")) + " left out by the solve)");
  text += row("time", rounded(number(m, "seconds")) + " s, " + rounded(number(m, "frames_per_second")) +
                          " frames/s (polytopes " + rounded(number(m, "polytope_seconds")) +
                          " s, registration " + rounded(number(m, "registration_seconds")) + " s, solve " +
                          rounded(number(m, "solve_seconds")) + " s)");
  if (count(m, "odometry_scale_links") > 0)
    text += row("odometry", "scale " + rounded(number(m, "odometry_scale"), 5) + ", yaw drift " +
                                rounded(1e3 * number(m, "odometry_yaw_per_m")) + " mrad/m, from " +
                                std::to_string(count(m, "odometry_scale_links_used")) + " of " +
                                std::to_string(count(m, "odometry_scale_links")) +
                                " keyframe-to-keyframe registrations (applied to the given odometry)");
  text += row("free space", rounded(number(m, "union_volume_m3")) + " m^3 covered (overlaps once; " +
                                rounded(number(m, "total_volume_m3")) + " m^3 summed over polytopes)");
  if (m.contains("ate_keyframes_optimized_m")) {
    text += row("ATE", "odometry " + rounded(number(m, "ate_keyframes_odometry_m")) + " m, optimised " +
                           rounded(number(m, "ate_keyframes_optimized_m")) +
                           " m (RMSE of the keyframe positions against the ground truth)");
    if (m.contains("ate_frames_optimized_m"))
      text += row("", "odometry " + rounded(number(m, "ate_frames_odometry_m")) + " m, optimised " +
                          rounded(number(m, "ate_frames_optimized_m")) + " m (the same over every frame)");
    if (m.contains("loops_false"))
      text += row("loop truth", std::to_string(count(m, "loops_false")) + " of " +
                                    std::to_string(count(m, "loops")) +
                                    " loops off by more than 1 m after the solve (largest error " +
                                    rounded(number(m, "loop_max_error_m")) + " m); " +
                                    std::to_string(count(m, "revisit_segments_closed")) + " of " +
                                    std::to_string(count(m, "revisit_segments")) + " revisits closed");
  } else {
    text += row("ATE", why_no_ate(m));
  }
  if (m.contains("drift_translation_percent"))
    text += row("drift", rounded(number(m, "drift_translation_percent")) + " %, " +
                             rounded(number(m, "drift_rotation_deg_per_m")) +
                             " deg/m (odometry, KITTI metric over 100-800 m segments)");
  if (m.contains("gt_points_inside_before")) {
    const std::size_t samples = count(m, "gt_surface_points");
    text += row("inside", "surface samples more than 0.1 m inside a polytope (should be none):");
    text += row("", "odometry poses " + fraction(count(m, "gt_points_inside_before"), samples));
    text += row("", "optimised poses " + fraction(count(m, "gt_points_inside_after"), samples));
    text += row("", "true poses " + fraction(count(m, "gt_points_inside_true_poses"), samples));
  }
  text += row("wrote", out +
                           ": map.topomap, config.yaml, metrics.json (every figure, full precision), "
                           "4 trajectories, manifest.json");
  return text;
}

}  // namespace topomap::mapping
