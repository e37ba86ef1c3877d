// `topomap export`'s pictures as a user makes them: the top view (SVG parsed back as XML, PNG decoded:
// its size is the SVG's and it is not blank), `--plot-trajectory` against a given ground truth, and the
// refusals: no ground truth, a bad file name, an output equal to an input, a ground truth too short for
// the map, a failed write or renderer. No stray file is left beside the outputs.
#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "io/kitti_files.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "tests/support/svg_elements.hpp"
#include "tests/support/synthetic_map.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tools/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using topomap::testing::CliRun;
using topomap::testing::names_in;
using topomap::testing::of_class;
using topomap::testing::point_count;
using topomap::testing::read_all;
using topomap::testing::svg_elements;

struct Image {
  std::size_t width = 0, height = 0;
  std::vector<unsigned char> rgba;  ///< 4 bytes a pixel, rows top to bottom
};

/// Decodes PNG bytes with libpng; an empty image when they are not a PNG.
Image decode_png(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0) return {};
  image.format = PNG_FORMAT_RGBA;
  Image out;
  out.width = image.width;
  out.height = image.height;
  out.rgba.resize(out.width * out.height * 4);
  if (png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr) == 0) return {};
  return out;
}

/// The share of pixels that are not white, and the number of distinct colours.
std::pair<double, std::size_t> ink(const Image& image) {
  std::size_t coloured = 0;
  std::set<std::uint32_t> colours;
  for (std::size_t p = 0; p + 3 < image.rgba.size(); p += 4) {
    const unsigned char* c = &image.rgba[p];
    if (c[0] < 250 || c[1] < 250 || c[2] < 250) ++coloured;
    colours.insert(static_cast<std::uint32_t>(c[0]) << 16 | static_cast<std::uint32_t>(c[1]) << 8 | c[2]);
  }
  return {static_cast<double>(coloured) /
              static_cast<double>(std::max<std::size_t>(1, image.width * image.height)),
          colours.size()};
}

class ExportPictures : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap"))
      GTEST_SKIP() << "no build/bin/topomap (build the topomap target)";
    topomap::mapping::SyntheticMapOptions options;
    options.columns = 5;
    options.rows = 2;
    options.ray_planes = 8;
    options.drift_yaw_rad = 0.02;  // the odometry drifts: before, after and overlay panels
    const topomap::mapping::TopoMap made = topomap::mapping::make_synthetic_map(options);
    fs::create_directories(dir.path() / "work");
    map = file("map.topomap");
    topomap::mapping::save_map(map, made);
    keyframes = made.keyframes.size();
    // The optimised poses are the truth (lidar poses: the map's source is not here to give a calib.txt);
    // frames between keyframes repeat the last keyframe's pose.
    topomap::io::Poses truth;
    for (const auto& k : made.keyframes)
      while (truth.size() <= k.frame_index) truth.push_back(k.T_world_keyframe);
    topomap::io::write_kitti_poses(file("truth.txt"), truth);
    truth.resize(made.keyframes.back().frame_index);  // one pose short of the last keyframe
    topomap::io::write_kitti_poses(file("short.txt"), truth);
    std::ofstream(file("metrics.json"))
        << R"({"keyframes": 10, "polytopes": 10, "loop_keyframes": [[0, 9], [1, 8]]})";
  }
  CliRun run(const std::vector<std::string>& args, rlim_t file_limit_bytes = 0,
             const char* path_variable = nullptr) const {
    return topomap::testing::run_topomap(args, scratch.path(), file_limit_bytes, path_variable);
  }
  std::string file(const std::string& name) const { return (dir.path() / "work" / name).string(); }
  std::set<std::string> names() const { return names_in(dir.path() / "work"); }
  static std::set<std::string> inputs() { return {"map.topomap", "metrics.json", "truth.txt", "short.txt"}; }
  static void expect_refused(const CliRun& r, const std::vector<std::string>& named) {
    EXPECT_EQ(r.exit_code, 1) << r.command << "\n" << r.out << r.err;
    EXPECT_EQ(r.signal, 0) << r.command;
    for (const std::string& name : named)
      EXPECT_NE(r.err.find(name), std::string::npos) << r.command << ": no '" << name << "' in\n" << r.err;
  }
  topomap::testing::TempDir dir, scratch;
  std::string map;
  std::size_t keyframes = 0;
};

TEST_F(ExportPictures, TopViewShowsLoopsTruthLegendAndThePngIsItsSizeAndNotBlank) {
  const CliRun r = run({"export", map, "--svg", file("top.svg"), "--png", file("top.png"), "--ground-truth",
                        file("truth.txt")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg_text = read_all(file("top.svg"));
  const auto svg = svg_elements(svg_text);
  EXPECT_EQ(of_class(svg, "loop-edge").size(), 3u * 2u) << "two loops in each of three panels";
  EXPECT_EQ(of_class(svg, "legend-entry").size(), 8u);
  EXPECT_EQ(of_class(svg, "ground-truth").size(), 3u);
  EXPECT_EQ(of_class(svg, "footprint", "optimised").size(), 10u);
  const std::size_t ids = of_class(svg, "polytope-id", "optimised").size();
  EXPECT_GT(ids, 0u);
  EXPECT_NE(r.out.find(std::to_string(ids) + " polytope ids labelled"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 loop closures from " + file("metrics.json")), std::string::npos) << r.out;

  const Image png = decode_png(read_all(file("top.png")));
  ASSERT_GT(png.width, 0u) << "not a PNG";
  EXPECT_EQ(std::to_string(png.width), svg[0].attribute("width"));
  EXPECT_EQ(std::to_string(png.height), svg[0].attribute("height"));
  const auto [share, colours] = ink(png);
  EXPECT_GT(share, 0.05) << "the footprints cover part of the picture";
  EXPECT_GT(colours, 20u) << "footprints in several colours";

  ASSERT_EQ(run({"export", map, "--png", file("alone.png")}).exit_code, 0);
  std::set<std::string> expected = inputs();
  expected.insert({"top.svg", "top.png", "alone.png"});
  EXPECT_EQ(names(), expected) << "--png alone leaves no .svg or temporary file";
}

TEST_F(ExportPictures, PlotTrajectoryHasAPointPerKeyframeForEachPoseSet) {
  const CliRun r =
      run({"export", map, "--plot-trajectory", file("error.svg"), "--ground-truth", file("truth.txt")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto svg = svg_elements(read_all(file("error.svg")));
  const auto series = of_class(svg, "series");
  ASSERT_EQ(series.size(), 2u);
  for (const auto& s : series)
    EXPECT_EQ(point_count(s.attribute("points")), keyframes) << s.attribute("data-series");
  EXPECT_EQ(of_class(svg, "loop-mark").size(), 2u) << "the loops of metrics.json beside the map";
  EXPECT_NE(r.out.find("position error of " + std::to_string(keyframes) + " keyframes"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("taken as lidar poses"), std::string::npos) << "says how the truth was read:\n"
                                                                   << r.out;

  ASSERT_EQ(run({"export", map, "--plot-trajectory", file("error.png"), "--ground-truth", file("truth.txt")})
                .exit_code,
            0);
  const Image png = decode_png(read_all(file("error.png")));
  EXPECT_EQ(png.width, 900u);
  EXPECT_EQ(png.height, 520u);
  EXPECT_GT(ink(png).second, 10u) << "curves, grid and text";
  std::set<std::string> expected = inputs();
  expected.insert({"error.svg", "error.png"});
  EXPECT_EQ(names(), expected) << "the PNG plot leaves no .svg or temporary file";
}

TEST_F(ExportPictures, PlotTrajectoryWithoutGroundTruthIsRefusedNamingWhatToGive) {
  const CliRun r = run({"export", map, "--svg", file("top.svg"), "--plot-trajectory", file("error.png")});
  expect_refused(
      r, {"--plot-trajectory", file("error.png"), "no ground truth", "is not here", "--ground-truth FILE"});
  EXPECT_EQ(names(), inputs()) << "nothing is written, not even the top view";
}

TEST_F(ExportPictures, BadPlotNamesSamePathsAndShortTruthAreRefusedBeforeWriting) {
  expect_refused(
      run({"export", map, "--plot-trajectory", file("error.jpg"), "--ground-truth", file("truth.txt")}),
      {"--plot-trajectory", "error.jpg", ".png or .svg"});
  expect_refused(run({"export", map, "--svg", file("a.svg"), "--plot-trajectory", file("a.svg")}),
                 {"--svg and --plot-trajectory"});
  expect_refused(run({"export", map, "--plot-trajectory", file("g.svg"), "--ground-truth", file("g.svg")}),
                 {"--plot-trajectory", "--ground-truth"});
  // The metrics.json beside the map is read for its loop closures, by export and view alike.
  const std::string metrics = read_all(file("metrics.json"));
  expect_refused(run({"export", map, "--svg", file("metrics.json")}),
                 {"--svg", "metrics.json beside the map"});
  expect_refused(run({"view", map, "--out", file("metrics.json")}), {"--out", "metrics.json beside the map"});
  EXPECT_EQ(read_all(file("metrics.json")), metrics);
  expect_refused(run({"export", map, "--svg", file("b.svg"), "--metrics", file("b.svg")}),
                 {"--svg", "--metrics"});
  expect_refused(
      run({"export", map, "--plot-trajectory", file("e.svg"), "--ground-truth", file("short.txt")}),
      {"short.txt", "has 45 poses", "keyframe 9", "frame 45"});
  expect_refused(
      run({"export", map, "--plot-trajectory", file("e.svg"), "--ground-truth", dir.path().string()}),
      {"--ground-truth", "is a directory"});
  EXPECT_EQ(names(), inputs());
}

TEST_F(ExportPictures, AFailedPlotWriteOrRenderLeavesThePreviousPlot) {
  const std::string previous = "the previous, good plot\n";
  std::ofstream(file("error.svg"), std::ios::binary) << previous;
  expect_refused(
      run({"export", map, "--plot-trajectory", file("error.svg"), "--ground-truth", file("truth.txt")}, 1024),
      {file("error.svg"), "cannot write"});
  EXPECT_EQ(read_all(file("error.svg")), previous);

  std::ofstream(file("error.png"), std::ios::binary) << previous;
  const fs::path fake = scratch.path() / "fake";
  fs::create_directories(fake);
  std::ofstream(fake / "rsvg-convert") << "#!/bin/sh\necho 'cannot parse the SVG' >&2\nexit 3\n";
  fs::permissions(fake / "rsvg-convert", fs::perms::owner_all);
  expect_refused(
      run({"export", map, "--plot-trajectory", file("error.png"), "--ground-truth", file("truth.txt")}, 0,
          fake.c_str()),
      {"--plot-trajectory", "trajectory error plot", "cannot parse the SVG"});
  EXPECT_EQ(read_all(file("error.png")), previous);
  std::set<std::string> expected = inputs();
  expected.insert({"error.svg", "error.png"});
  EXPECT_EQ(names(), expected) << "no temporary file is left";
}

}  // namespace
