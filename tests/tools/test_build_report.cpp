// What `topomap build` tells the user it did: which poses it used (printed and in metrics.json), a short
// end-of-run table with rounded numbers (metrics.json keeps full precision), what it did to an existing
// output folder (its own files replaced, an earlier build's extra files removed, any other file left and
// named), and the default output folder results/<sequence>_<date-time> with its results/latest link.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "mapping/pipeline/build_summary.hpp"
#include "tests/tools/build_case.hpp"

namespace topomap::build_case {
namespace {

nlohmann::json metrics_of(const fs::path& out) {
  std::ifstream in(out / "metrics.json");
  return nlohmann::json::parse(in, nullptr, false);
}

/// The most significant digits of any decimal fraction in `text` ("0.00300" has 3, "3.5812" has 5).
int most_significant_digits(const std::string& text) {
  int most = 0;
  const std::regex decimal(R"(\d+\.\d+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), decimal); it != std::sregex_iterator();
       ++it) {
    std::string digits = it->str();
    digits.erase(digits.find('.'), 1);
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
    most = std::max(most, static_cast<int>(digits.size()));
  }
  return most;
}

/// A 3-frame room sequence in `good/` (poses.txt along x) and a copy of its poses as `other_poses.txt`.
class BuildReport : public ::testing::Test {
 protected:
  void SetUp() override {
    write_sequence(dir_.path() / "good", {points(room_scan()), points(room_scan()), points(room_scan())});
    fs::copy_file(dir_.path() / "good" / "poses.txt", dir_.path() / "other_poses.txt");
  }
  Outcome build(std::vector<std::string> extra) const {
    std::vector<std::string> args = {"build", dir_.file("good"), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args, dir_);
  }
  testing::TempDir dir_;
};

TEST_F(BuildReport, PosesSourceSaysWhichPosesWereUsedAndWhetherTheyAreTheGroundTruth) {
  const std::string sequence_poses =
      fs::absolute(dir_.path() / "good" / "poses.txt").lexically_normal().string();
  // No --poses: the sequence's poses.txt, its ground truth, is the odometry.
  const Outcome own = build({"--out", dir_.file("own")});
  ASSERT_TRUE(own.exited(0)) << own.describe();
  EXPECT_NE(own.output.find("poses: " + sequence_poses + ", the sequence's ground truth, used as odometry"),
            std::string::npos)
      << own.output;
  nlohmann::json source = metrics_of(dir_.file("own"))["poses_source"];
  EXPECT_EQ(source["kind"], "sequence");
  EXPECT_EQ(source["path"], sequence_poses);
  EXPECT_EQ(source["ground_truth"], true);

  // --poses another file: that file, evaluated against poses.txt.
  const std::string other = fs::absolute(dir_.file("other_poses.txt")).string();
  const Outcome file = build({"--out", dir_.file("file"), "--poses", other});
  ASSERT_TRUE(file.exited(0)) << file.describe();
  EXPECT_NE(file.output.find("poses: " + other + " (--poses)"), std::string::npos) << file.output;
  source = metrics_of(dir_.file("file"))["poses_source"];
  EXPECT_EQ(source["kind"], "file");
  EXPECT_EQ(source["path"], other);
  EXPECT_EQ(source["ground_truth"], false);
  EXPECT_TRUE(metrics_of(dir_.file("file")).contains("ate_keyframes_optimized_m"));

  // --poses naming the sequence's own poses.txt (another spelling of it): ground truth again.
  const Outcome same =
      build({"--out", dir_.file("same"), "--poses", (dir_.path() / "good" / "." / "poses.txt").string()});
  ASSERT_TRUE(same.exited(0)) << same.describe();
  EXPECT_EQ(metrics_of(dir_.file("same"))["poses_source"]["ground_truth"], true);
  EXPECT_NE(same.output.find("its ground truth; the evaluation compares it with itself"), std::string::npos)
      << same.output;

  // --estimate-poses: the registration odometry although poses.txt is there, which it is evaluated against.
  const Outcome forced = build({"--out", dir_.file("forced"), "--estimate-poses"});
  ASSERT_TRUE(forced.exited(0)) << forced.describe();
  EXPECT_NE(forced.output.find("poses: estimated by icp odometry (--estimate-poses); the sequence's "
                               "poses.txt is the ground truth they are evaluated against"),
            std::string::npos)
      << forced.output;
  const nlohmann::json forced_metrics = metrics_of(dir_.file("forced"));
  source = forced_metrics["poses_source"];
  EXPECT_EQ(source["kind"], "registration");
  EXPECT_EQ(source["method"], "icp");
  EXPECT_EQ(source["ground_truth"], true);
  EXPECT_TRUE(forced_metrics.contains("odometry_frames_per_second")) << forced_metrics.dump();
  EXPECT_TRUE(forced_metrics.contains("ate_keyframes_odometry_m")) << forced_metrics.dump();
  // With --poses as well: refused before anything is read or written.
  const Outcome both = build({"--out", dir_.file("both"), "--estimate-poses", "--poses", other});
  EXPECT_FALSE(both.exited(0)) << both.describe();
  EXPECT_NE(both.output.find("--estimate-poses"), std::string::npos) << both.output;
  EXPECT_FALSE(fs::exists(dir_.file("both")));

  // No poses at all: the registration odometry, by its configured method.
  fs::remove(dir_.path() / "good" / "poses.txt");
  const Outcome estimated = build({"--out", dir_.file("estimated")});
  ASSERT_TRUE(estimated.exited(0)) << estimated.describe();
  EXPECT_NE(estimated.output.find("poses: estimated by icp odometry"), std::string::npos) << estimated.output;
  source = metrics_of(dir_.file("estimated"))["poses_source"];
  EXPECT_EQ(source["kind"], "registration");
  EXPECT_EQ(source["method"], "icp");
  EXPECT_EQ(source["ground_truth"], false);
  EXPECT_FALSE(source.contains("path"));
}

TEST(BuildSummary, NumbersAreRoundedToThreeSignificantDigits) {
  EXPECT_EQ(mapping::rounded(3.581234567), "3.58");
  EXPECT_EQ(mapping::rounded(0.29999999999999999), "0.300");
  EXPECT_EQ(mapping::rounded(4173.6), "4174");
  EXPECT_EQ(mapping::rounded(12.34567), "12.3");
  EXPECT_EQ(mapping::rounded(0.000123456), "0.000123");
  EXPECT_EQ(mapping::rounded(0.0), "0");
  EXPECT_EQ(mapping::rounded(-0.0001), "-0.000100");
  EXPECT_EQ(mapping::rounded(2.5e12), "2.5e+12");
}

TEST(BuildSummary, ATableWithDefinitionsAndDenominators) {
  const nlohmann::json m = {{"frames", 1700},
                            {"unreadable_frames", 1},
                            {"frames_unobserved", 2},
                            {"frames_out_of_memory", 0},
                            {"keyframes", 159},
                            {"polytopes", 159},
                            {"edges", 412},
                            {"loops", 4},
                            {"loops_rejected", 7},
                            {"loops_rejected_by_solve", 1},
                            {"seconds", 123.456789},
                            {"frames_per_second", 13.77032876},
                            {"polytope_seconds", 20.123456},
                            {"registration_seconds", 3.3333333},
                            {"solve_seconds", 0.01234567},
                            {"union_volume_m3", 4173.61234},
                            {"total_volume_m3", 5230.0001},
                            {"ate_keyframes_odometry_m", 3.5812345},
                            {"ate_keyframes_optimized_m", 1.2345678},
                            {"ate_frames_odometry_m", 3.4012345},
                            {"ate_frames_optimized_m", 1.2012345},
                            {"loops_false", 0},
                            {"loop_max_error_m", 0.0923456},
                            {"revisit_segments", 2},
                            {"revisit_segments_closed", 1},
                            {"gt_points_inside_before", 1234},
                            {"gt_points_inside_after", 56},
                            {"gt_points_inside_true_poses", 3},
                            {"gt_surface_points", 100000}};
  const std::string text = mapping::build_summary(m, "OUT");
  for (const char* expected :
       {"      frames  1700 processed, 3 skipped (1 unreadable, 2 observed too little, 0 too large for "
        "memory)\n",
        "         map  159 keyframes, 159 polytopes, 412 edges",
        "       loops  4 closed (7 candidates refused", "1 left out by the solve)",
        "        time  123 s, 13.8 frames/s", "  free space  4174 m^3 covered",
        "         ATE  odometry 3.58 m, optimised 1.23 m (RMSE of the keyframe positions against the ground "
        "truth)",
        "odometry 3.40 m, optimised 1.20 m (the same over every frame)",
        "  loop truth  0 of 4 loops off by more than 1 m after the solve (largest error 0.0923 m); 1 of 2 "
        "revisits closed",
        "odometry poses 1234 of 100000 (1.23 %)", "optimised poses 56 of 100000 (0.0560 %)",
        "true poses 3 of 100000 (0.00300 %)", "       wrote  OUT: map.topomap"})
    EXPECT_NE(text.find(expected), std::string::npos) << "no '" << expected << "' in\n" << text;
  // No fraction with more than three significant digits (nothing like 3.5812345).
  EXPECT_EQ(most_significant_digits(text), 3) << text;
  EXPECT_EQ(most_significant_digits("a 3.5812 b 0.00300"), 5);
  EXPECT_LE(std::count(text.begin(), text.end(), '\n'), 14) << text;

  // Without ground truth, the ATE row says why there is none.
  const nlohmann::json built_on_truth = {{"poses_source", {{"kind", "sequence"}}}};
  EXPECT_NE(mapping::build_summary(built_on_truth, "OUT")
                .find("ATE  not computed: the map was built on the sequence's ground truth"),
            std::string::npos);
}

TEST_F(BuildReport, ThePrintedSummaryIsRoundedWhileMetricsJsonKeepsFullPrecision) {
  const Outcome made = build({"--out", dir_.file("out"), "--poses", dir_.file("other_poses.txt")});
  ASSERT_TRUE(made.exited(0)) << made.describe();
  for (const char* row : {"      frames  3 processed", "         map  ", "       loops  ", "        time  ",
                          "         ATE  odometry ", "       wrote  "})
    EXPECT_NE(made.output.find(row), std::string::npos) << "no '" << row << "' in\n" << made.output;
  EXPECT_LE(most_significant_digits(made.output.substr(made.output.find("      frames"))), 3) << made.output;
  const nlohmann::json m = metrics_of(dir_.file("out"));
  const double seconds = m["seconds"].get<double>();
  EXPECT_NE(made.output.find("time  " + mapping::rounded(seconds) + " s"), std::string::npos) << made.output;
  EXPECT_NE(m.dump().find(nlohmann::json(seconds).dump()), std::string::npos);  // the full double
}

TEST_F(BuildReport, AnExistingOutputFolderKeepsOtherFilesAndLosesOnlyTheEarlierBuildsOwn) {
  const fs::path out = dir_.path() / "out";
  ASSERT_TRUE(build({"--out", out.string()}).exited(0));
  // A view exported beside the map, and a file the earlier build's manifest claims it wrote.
  std::ofstream(out / "map.svg") << "<svg/>";
  nlohmann::json manifest = nlohmann::json::parse(file_bytes(out / "manifest.json"));
  EXPECT_EQ(manifest["written_by"], "topomap build");
  ASSERT_EQ(manifest["files"].size(), 8u);
  manifest["files"].push_back("old_extra.txt");
  manifest["files"].push_back("../outside.txt");  // never a path out of the folder
  std::ofstream(out / "manifest.json") << manifest.dump();
  std::ofstream(out / "old_extra.txt") << "from an older build";
  std::ofstream(dir_.path() / "outside.txt") << "not the build's";

  const Outcome again = build({"--out", out.string()});
  ASSERT_TRUE(again.exited(0)) << again.describe();
  EXPECT_NE(again.output.find(out.string() + ": replaced the 8 files of an earlier build"), std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("removed what an earlier build wrote and this one does not: old_extra.txt"),
            std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("left alone 1 file that build did not write (made before this run, they may "
                              "not match the new map): map.svg"),
            std::string::npos)
      << again.output;
  EXPECT_FALSE(fs::exists(out / "old_extra.txt"));
  EXPECT_EQ(file_bytes(out / "map.svg"), "<svg/>");
  EXPECT_TRUE(fs::exists(dir_.path() / "outside.txt"));
  EXPECT_EQ(nlohmann::json::parse(file_bytes(out / "manifest.json"))["files"].size(), 8u);

  // A failing build leaves everything byte-identical, the other files and the manifest included.
  const auto before = snapshot(out);
  const Outcome refused = build({"--out", out.string(), "--first", "7"});
  EXPECT_TRUE(refused.exited(1)) << refused.describe();
  EXPECT_TRUE(snapshot(out) == before) << "a refused build changed the folder";
}

TEST_F(BuildReport, WithoutOutTheResultsGoToAFolderNamedAfterTheSequenceAndTimeWithALatestLink) {
  const fs::path work = dir_.path() / "work";
  fs::create_directories(work);
  const fs::path here = fs::current_path();
  fs::current_path(work);  // the default is relative to the working folder, which the program inherits
  const Outcome first = build({});
  fs::current_path(here);
  ASSERT_TRUE(first.exited(0)) << first.describe();
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(work / "results"))
    if (e.is_directory() && !e.is_symlink()) folders.push_back(e.path());
  ASSERT_EQ(folders.size(), 1u);
  const std::string name = folders[0].filename().string();
  EXPECT_TRUE(std::regex_match(name, std::regex(R"(good_\d{4}-\d\d-\d\d_\d\d-\d\d-\d\d)"))) << name;
  EXPECT_TRUE(fs::exists(folders[0] / "map.topomap"));
  ASSERT_TRUE(fs::is_symlink(work / "results" / "latest"));
  EXPECT_EQ(fs::read_symlink(work / "results" / "latest"), fs::path(name));
  EXPECT_NE(first.output.find("output folder: results/" + name), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("results/latest -> " + name), std::string::npos) << first.output;

  // A `latest` that is not a link is not replaced, and the run says so.
  fs::remove(work / "results" / "latest");
  fs::create_directories(work / "results" / "latest");
  fs::current_path(work);
  const Outcome second = build({});
  fs::current_path(here);
  ASSERT_TRUE(second.exited(0)) << second.describe();
  EXPECT_NE(second.output.find("results/latest exists and is not a link: left alone"), std::string::npos)
      << second.output;
  EXPECT_TRUE(fs::is_directory(work / "results" / "latest") && !fs::is_symlink(work / "results" / "latest"));
}

}  // namespace
}  // namespace topomap::build_case
