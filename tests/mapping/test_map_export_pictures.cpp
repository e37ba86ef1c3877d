// The pictures of `topomap export` read back: the top view's SVG parsed as XML (legend entries, polytope
// ids, loop edges, ground truth and the overlay counted against the map), the trajectory error plot
// (one point per keyframe, RMSE equal to the ATE), and the loop records and ground truth they draw.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "io/error.hpp"
#include "map_test_support.hpp"
#include "mapping/export/map_export.hpp"
#include "mapping/export/plot_trajectory_error.hpp"
#include "mapping/pipeline/evaluation.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/svg_elements.hpp"
#include "tests/support/temp_dir.hpp"

namespace topomap::mapping {
namespace {

using topomap::testing::of_class;
using topomap::testing::point_count;
using topomap::testing::svg_elements;

/// The optimised poses of `map` as a ground truth indexed by frame (keyframe k is frame 5 k): the
/// drifting odometry is then the only error.
GroundTruth truth_of(const TopoMap& map) {
  GroundTruth truth;
  truth.file = "truth.txt";
  truth.T_world_lidar.resize(map.keyframes.back().frame_index + 1, Eigen::Isometry3d::Identity());
  for (const Keyframe& k : map.keyframes) truth.T_world_lidar[k.frame_index] = k.T_world_keyframe;
  return truth;
}

/// Text boxes of the id labels, as the export sizes them (10 px font, 6.5 px a character, 11 px high).
bool boxes_overlap(const topomap::testing::SvgElement& a, const topomap::testing::SvgElement& b) {
  const double ax = std::stod(a.attribute("x")), ay = std::stod(a.attribute("y"));
  const double bx = std::stod(b.attribute("x")), by = std::stod(b.attribute("y"));
  const double half_widths = 6.5 * static_cast<double>(a.text.size() + b.text.size()) / 2.0;
  return std::abs(ax - bx) < half_widths - 0.2 && std::abs(ay - by) < 11.0 - 0.2;  // 0.2: printed rounding
}

TEST(TopView, LegendIdsLoopEdgesTruthAndOverlayMatchTheMap) {
  const TopoMap map = testing::small_map();
  const GroundTruth truth = truth_of(map);
  TopViewOptions options;
  options.map_name = "small & drifting";  // escaped in the title, or the XML would not parse
  options.loops = LoopPairs{{0, 5}, {1, 4}};
  options.loops_source = "metrics.json";
  options.ground_truth = &truth;
  ExportStats stats;
  const auto svg = svg_elements(svg_document(map, stats, options));
  ASSERT_TRUE(stats.side_by_side);

  // Legend: both trajectories, keyframes, start, loops, polytopes, ground truth, correction.
  EXPECT_EQ(of_class(svg, "legend-entry").size(), 8u);
  EXPECT_EQ(stats.legend_entries, 8u);
  for (const char* panel : {"odometry", "optimised"}) {
    EXPECT_EQ(of_class(svg, "footprint", panel).size(), map.polytopes.size()) << panel;
    const auto loops = of_class(svg, "loop-edge", panel);
    ASSERT_EQ(loops.size(), 2u) << panel;
    EXPECT_EQ(loops[0].attribute("data-keyframes"), "0 5");
    EXPECT_EQ(loops[1].attribute("data-keyframes"), "1 4");
    const auto truth_line = of_class(svg, "ground-truth", panel);
    ASSERT_EQ(truth_line.size(), 1u) << panel;
    EXPECT_EQ(point_count(truth_line[0].attribute("points")), map.keyframes.size());
    EXPECT_EQ(of_class(svg, "keyframe", panel).size(), map.keyframes.size());
    EXPECT_EQ(of_class(svg, "start", panel).size(), 1u);
    // Ids: each an id of the map, at most once a panel, and no two labels overlap.
    const auto ids = of_class(svg, "polytope-id", panel);
    EXPECT_GT(ids.size(), 0u) << panel;
    std::set<std::string> seen;
    for (std::size_t a = 0; a < ids.size(); ++a) {
      EXPECT_LT(std::stoul(ids[a].text), map.polytopes.size());
      EXPECT_TRUE(seen.insert(ids[a].text).second) << "id " << ids[a].text << " twice in " << panel;
      for (std::size_t b = 0; b < a; ++b)
        EXPECT_FALSE(boxes_overlap(ids[a], ids[b]))
            << ids[a].text << " and " << ids[b].text << " in " << panel;
    }
    if (std::string(panel) == "optimised") {
      EXPECT_EQ(ids.size(), stats.ids_labelled);
    }
  }
  // The overlay: both trajectories, a correction per keyframe, the loops once, centred on the keyframe
  // that moved most.
  EXPECT_EQ(of_class(svg, "trajectory", "both").size(), 2u);
  EXPECT_EQ(of_class(svg, "correction", "both").size(), map.keyframes.size());
  EXPECT_EQ(of_class(svg, "loop-edge", "both").size(), 2u);
  EXPECT_EQ(stats.loop_edges_drawn, 6u);
  double largest = 0.0;
  KeyframeId moved_most = 0;
  for (const Keyframe& k : map.keyframes) {
    const double d =
        (k.T_world_keyframe.translation() - k.T_world_keyframe_odometry.translation()).head<2>().norm();
    if (d > largest) largest = d, moved_most = k.id;
  }
  EXPECT_EQ(stats.overlay_keyframe, moved_most);
  EXPECT_NEAR(stats.largest_correction_m, largest, 1e-12);
  EXPECT_GE(stats.overlay_zoom, 1.0);
  // The title says which poses each panel shows, and which ground truth.
  std::string titles;
  for (const auto& e : svg)
    if (e.tag == "text") titles += e.text + "\n";
  for (const char* said : {"small & drifting: top view", "before: odometry poses", "after: optimised poses",
                           "both overlaid", "ground truth: truth.txt", "loop closures from metrics.json"})
    EXPECT_NE(titles.find(said), std::string::npos) << said << " not in\n" << titles;
}

TEST(TopView, UnknownLoopsAndAbsentTruthAreSaidAndNotDrawn) {
  const TopoMap map = testing::small_map();
  TopViewOptions options;
  options.loops_source = "no metrics.json beside the map: loop closures unknown";
  options.no_ground_truth = "the map's sequence (unnamed) is not here";
  ExportStats stats;
  const auto svg = svg_elements(svg_document(map, stats, options));
  EXPECT_EQ(of_class(svg, "loop-edge").size(), 0u);
  EXPECT_EQ(of_class(svg, "ground-truth").size(), 0u);
  const auto legend = of_class(svg, "legend-entry");
  EXPECT_EQ(legend.size(), 7u) << "no ground-truth entry";
  std::string texts;
  for (const auto& e : svg)
    if (e.tag == "text") texts += e.text + "\n";
  EXPECT_NE(texts.find("loop closures: unknown"), std::string::npos) << texts;
  EXPECT_NE(texts.find("no ground truth: the map's sequence (unnamed) is not here"), std::string::npos)
      << texts;
}

TEST(TopView, OnePanelWithoutOverlayWhenThePosesAgree) {
  TopoMap map = testing::small_map();
  for (Keyframe& k : map.keyframes) k.T_world_keyframe_odometry = k.T_world_keyframe;
  ExportStats stats;
  const auto svg = svg_elements(svg_document(map, stats, {}));
  EXPECT_FALSE(stats.side_by_side);
  EXPECT_EQ(stats.overlay_zoom, 0.0);
  EXPECT_EQ(of_class(svg, "panel").size(), 1u);
  EXPECT_EQ(of_class(svg, "footprint", "optimised").size(), map.polytopes.size());
  EXPECT_EQ(of_class(svg, "legend-entry").size(), 5u);  // one trajectory, keyframes, start, loops, polytopes
}

TEST(TopView, OverlayShowsTheWholeMapWhenNoKeyframeMoved) {
  TopoMap map = testing::small_map();
  for (Keyframe& k : map.keyframes) {  // the same positions, headings a little off: nothing to zoom on
    k.T_world_keyframe_odometry = k.T_world_keyframe;
    k.T_world_keyframe_odometry.rotate(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()));
  }
  ExportStats stats;
  const auto svg = svg_elements(svg_document(map, stats, {}));
  ASSERT_TRUE(stats.side_by_side);
  EXPECT_EQ(stats.largest_correction_m, 0.0);
  EXPECT_EQ(stats.overlay_zoom, 1.0);
  EXPECT_EQ(of_class(svg, "panel").size(), 3u);
}

TEST(TopView, DenseMapsLabelOnlyTheIdsThatFit) {
  SyntheticMapOptions options;
  options.columns = 40;
  options.rows = 30;
  options.spacing_m = 2.0;  // boxes of 10 m every 2 m: 1200 footprints piled on each other
  const TopoMap map = make_synthetic_map(options);
  ExportStats stats;
  const auto svg = svg_elements(svg_document(map, stats, {}));
  const auto ids = of_class(svg, "polytope-id");
  EXPECT_EQ(ids.size(), stats.ids_labelled);
  EXPECT_GT(ids.size(), 50u);
  EXPECT_LT(ids.size(), map.polytopes.size()) << "1200 labels cannot fit without overlapping";
  for (std::size_t a = 0; a < ids.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      ASSERT_FALSE(boxes_overlap(ids[a], ids[b])) << ids[a].text << " " << ids[b].text;
}

TEST(TrajectoryPlot, OnePointPerKeyframeAndTheRmseIsTheAte) {
  const TopoMap map = testing::small_map();
  const GroundTruth truth = truth_of(map);
  PlotStats stats;
  const LoopPairs loops{{0, 5}};
  const auto svg = svg_elements(trajectory_error_svg(map, truth, "small", &loops, stats));
  const auto series = of_class(svg, "series");
  ASSERT_EQ(series.size(), 2u);
  for (const auto& s : series) EXPECT_EQ(point_count(s.attribute("points")), map.keyframes.size());
  EXPECT_EQ(series[0].attribute("data-series"), "odometry");
  EXPECT_EQ(stats.points, map.keyframes.size());
  EXPECT_EQ(of_class(svg, "loop-mark").size(), 1u);
  EXPECT_EQ(of_class(svg, "legend-entry").size(), 3u);
  std::string labels;
  for (const auto& e : svg) labels += e.text + "\n";
  for (const char* said :
       {"distance travelled along the ground truth (m)", "position error (m)", "truth.txt"})
    EXPECT_NE(labels.find(said), std::string::npos) << said;

  const TrajectoryErrors& e = stats.errors;
  io::Poses truth_poses = truth.T_world_lidar;
  EXPECT_NEAR(e.odometry_rmse_m, ate_rmse(map, truth_poses, PoseSet::odometry), 1e-12);
  EXPECT_NEAR(e.optimised_rmse_m, ate_rmse(map, truth_poses, PoseSet::optimised), 1e-12);
  EXPECT_LT(e.optimised_rmse_m, 1e-9) << "the truth is the optimised trajectory";
  EXPECT_GT(e.odometry_rmse_m, 0.1) << "0.02 rad of yaw drift a keyframe over 8 m steps";
  EXPECT_EQ(e.distance_m.front(), 0.0);
  EXPECT_TRUE(std::is_sorted(e.distance_m.begin(), e.distance_m.end()));
  EXPECT_NEAR(e.distance_m.back(), 5 * 8.0, 1e-9) << "five 8 m steps of the serpentine";
}

TEST(GroundTruthFile, GivenWithoutItsSequenceItIsTakenAsLidarPosesAndMustCoverTheKeyframes) {
  topomap::testing::TempDir dir;
  const TopoMap map = testing::small_map();  // no source folder: nothing to convert with
  io::write_kitti_poses(dir.file("truth.txt"), truth_of(map).T_world_lidar);
  std::string why;
  const auto truth = find_ground_truth(map, dir.file("truth.txt"), "--ground-truth", why);
  ASSERT_TRUE(truth.has_value());
  EXPECT_NE(truth->note.find("taken as lidar poses"), std::string::npos) << truth->note;
  EXPECT_EQ(truth->T_world_lidar.size(), map.keyframes.back().frame_index + 1);

  io::Poses short_truth = truth_of(map).T_world_lidar;
  short_truth.resize(10);
  io::write_kitti_poses(dir.file("short.txt"), short_truth);
  const std::string message = topomap::testing::error_of<io::IoError>(
      [&] { find_ground_truth(map, dir.file("short.txt"), "--ground-truth", why); });
  for (const char* said : {"short.txt", "has 10 poses", "keyframe 2", "frame 10"})
    EXPECT_NE(message.find(said), std::string::npos) << said << " not in " << message;

  EXPECT_FALSE(find_ground_truth(map, "", "--ground-truth", why).has_value());
  EXPECT_NE(why.find("is not here"), std::string::npos) << why;
}

TEST(LoopRecords, BesideTheMapOrGivenAndCheckedAgainstTheMap) {
  topomap::testing::TempDir dir;
  const TopoMap map = testing::small_map();
  const std::string map_path = dir.file("map.topomap");
  EXPECT_FALSE(read_loop_records(map_path, "", map).loops.has_value()) << "no metrics.json";
  dir.write("metrics.json", R"({"keyframes": 6, "polytopes": 6, "loop_keyframes": [[0, 5]]})");
  const LoopRecords beside = read_loop_records(map_path, "", map);
  ASSERT_TRUE(beside.loops.has_value());
  EXPECT_EQ(*beside.loops, (LoopPairs{{0, 5}}));
  dir.write("metrics.json", R"({"keyframes": 7, "loop_keyframes": [[0, 5]]})");
  const LoopRecords other = read_loop_records(map_path, "", map);
  EXPECT_FALSE(other.loops.has_value());
  EXPECT_NE(other.warning.find("not the metrics of this map"), std::string::npos) << other.warning;
  dir.write("bad.json", R"({"loop_keyframes": [[0, 6]]})");
  const std::string message = topomap::testing::error_of<io::IoError>(
      [&] { read_loop_records(map_path, dir.file("bad.json"), map); });
  for (const char* said : {"bad.json", "/loop_keyframes/0", "keyframe 6", "6 keyframes"})
    EXPECT_NE(message.find(said), std::string::npos) << said << " not in " << message;
}

}  // namespace
}  // namespace topomap::mapping
