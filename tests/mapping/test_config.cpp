// The mapping configuration: YAML round trip and errors that name the file, line and key.
#include "mapping/config/config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "tests/support/temp_dir.hpp"

namespace topomap::mapping {
namespace {

std::string error_of(const std::string& path) {
  try {
    load_config(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Config, RoundTripThroughYaml) {
  testing::TempDir dir;
  MappingConfig c;
  c.voxel_size = 0.125;
  c.box_min = Eigen::Vector3d(-8, -7, -1);
  c.loop_loss = LoopLoss::huber;
  c.loop_closure = false;
  c.polytope_split = false;
  const std::string path = dir.write("c.yaml", to_yaml(c));
  const MappingConfig back = load_config(path);
  EXPECT_FALSE(back.polytope_split);
  EXPECT_TRUE(back.polytope_relax);
  EXPECT_EQ(back.voxel_size, 0.125);
  EXPECT_EQ(back.box_min, c.box_min);
  EXPECT_EQ(back.loop_loss, LoopLoss::huber);
  EXPECT_FALSE(back.loop_closure);
  EXPECT_EQ(to_yaml(back), to_yaml(c));
}

TEST(Config, YamlNumbersAreTheShortestTextThatReadsBackExactly) {
  testing::TempDir dir;
  MappingConfig c;
  c.voxel_size = 0.3;              // 0.29999999999999999 with 17 digits
  c.loop_sigma_translation = 0.1;  // 0.10000000000000001
  c.exit_margin = 1.0 / 3.0;       // needs all 17 digits
  c.box_min = Eigen::Vector3d(-10.1, -7, -1.5);
  const std::string yaml = to_yaml(c);
  EXPECT_NE(yaml.find("voxel_size: 0.3\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("loop_sigma_translation: 0.1\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("box_min: [-10.1, -7, -1.5]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("box_max: [10, 10, 1.5]"), std::string::npos) << yaml;  // not 1e+01
  EXPECT_NE(yaml.find("max_point_range: 80\n"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("e+"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("9999"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("0000001"), std::string::npos) << yaml;
  const MappingConfig back = load_config(dir.write("c.yaml", yaml));
  EXPECT_EQ(back.voxel_size, c.voxel_size);
  EXPECT_EQ(back.loop_sigma_translation, c.loop_sigma_translation);
  EXPECT_EQ(back.exit_margin, c.exit_margin);  // bit for bit
  EXPECT_EQ(back.box_min, c.box_min);
}

TEST(Config, MissingKeysKeepDefaults) {
  testing::TempDir dir;
  const MappingConfig c = load_config(dir.write("c.yaml", "voxel_size: 0.5\n"));
  EXPECT_EQ(c.voxel_size, 0.5);
  EXPECT_EQ(c.exit_margin, MappingConfig().exit_margin);
}

TEST(Config, UnknownKeyWrongTypeAndInvalidValueAreErrors) {
  testing::TempDir dir;
  const std::string unknown = dir.write("u.yaml", "voxel_size: 0.5\nvoxle_size: 1\n");
  EXPECT_NE(error_of(unknown).find(unknown + ":2: unknown key 'voxle_size'"), std::string::npos)
      << error_of(unknown);
  const std::string type = dir.write("t.yaml", "exit_margin: [1, 2]\n");
  EXPECT_NE(error_of(type).find("bad value for 'exit_margin'"), std::string::npos) << error_of(type);
  const std::string invalid = dir.write("i.yaml", "voxel_size: -1\n");
  EXPECT_NE(
      error_of(invalid).find(invalid + ":1: voxel_size must be a finite number in [0.01, 10] m; found -1"),
      std::string::npos)
      << error_of(invalid);
  const std::string box = dir.write("b.yaml", "box_min: [1, 2]\n");
  EXPECT_NE(error_of(box).find("box_min"), std::string::npos);
  const std::string syntax = dir.write("s.yaml", "a: [1, 2\n");
  EXPECT_NE(error_of(syntax).find(syntax + ":"), std::string::npos);
}

/// The keys of the configuration: the one table's, checked against the lines to_yaml writes.
std::vector<std::string> every_key() {
  std::vector<std::string> keys;
  for (const ConfigKeyInfo& info : config_keys()) keys.push_back(info.key);
  std::istringstream yaml(to_yaml(MappingConfig()));
  std::vector<std::string> written;
  for (std::string line; std::getline(yaml, line);)
    if (const auto colon = line.find(':'); colon != std::string::npos)
      written.push_back(line.substr(0, colon));
  EXPECT_EQ(written, keys) << "to_yaml and config_keys() disagree";
  return keys;
}

TEST(Config, EveryKeyRefusesNanInfinityAndHugeValuesNamingFileLineAndKey) {
  testing::TempDir dir;
  const std::vector<std::string> keys = every_key();
  ASSERT_GE(keys.size(), 30u);
  for (const std::string& key : keys) {
    for (const char* value : {".nan", ".inf", "-.inf", "1e300", "-1e300"}) {
      const std::string path = dir.write("k.yaml", "voxel_size: 0.3\n" + key + ": " + value + "\n");
      const std::string error = error_of(path);
      EXPECT_EQ(error.rfind(path + ":2: ", 0), 0u) << key << ": " << value << ": " << error;
      EXPECT_NE(error.find(key), std::string::npos) << key << ": " << value << ": " << error;
    }
  }
}

TEST(Config, TheRangeIsInTheMessage) {
  testing::TempDir dir;
  const std::string margin = dir.write("m.yaml", "exit_margin: .inf\n");
  EXPECT_EQ(error_of(margin), margin + ":1: exit_margin must be a finite number in [0, 100] m; found inf");
  const std::string factor = dir.write("f.yaml", "polytope_radius_factor: 1e300\n");
  EXPECT_EQ(error_of(factor),
            factor + ":1: polytope_radius_factor must be a finite number in (0.5, 100]; found 1e+300");
  const std::string points = dir.write("p.yaml", "keyframe_min_points: -1\n");
  EXPECT_EQ(error_of(points),
            points + ":1: keyframe_min_points must be an integer in [0, 10000000]; found -1");
  // A rule between keys names the key to change and the other's value.
  const std::string ranges = dir.write("r.yaml", "min_point_range: 2\nmax_point_range: 1\n");
  EXPECT_EQ(error_of(ranges), ranges + ":2: max_point_range must exceed min_point_range (2 m); found 1 m");
  const std::string radius = dir.write("rr.yaml", "box_min: [-10, -10, -1]\nrobot_radius: 1\n");
  EXPECT_NE(error_of(radius).find(radius + ":2: robot_radius must be less than the distance from the sensor "
                                           "to the nearest box face (1 m)"),
            std::string::npos)
      << error_of(radius);
  // Points nearer than min_point_range are ignored: a range beyond the box would leave a polytope on none.
  const std::string near = dir.write("n.yaml", "min_point_range: 20\n");
  EXPECT_EQ(error_of(near), near +
                                ":1: min_point_range must be less than the distance from the sensor to the "
                                "nearest box face (1.5 m); found 20 m");
  const std::string twice = dir.write("t.yaml", "voxel_size: 0.3\nvoxel_size: 0.4\n");
  EXPECT_EQ(error_of(twice), twice + ":2: 'voxel_size' given twice (first at " + twice + ":1)");
}

TEST(Config, ValidateChecksAConfigurationMadeInCode) {
  MappingConfig c;
  EXPECT_NO_THROW(c.validate());
  c.exit_margin = std::numeric_limits<double>::infinity();
  try {
    c.validate();
    ADD_FAILURE() << "an infinite exit_margin was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "configuration: exit_margin must be a finite number in [0, 100] m; found inf");
  }
  c = MappingConfig();
  c.keyframe_min_azimuth_coverage = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(Config, AFileThatCannotBeReadSaysWhyWithoutALineZero) {
  testing::TempDir dir;
  for (const std::string& path : {dir.path().string(), dir.file("missing.yaml")}) {
    const std::string error = error_of(path);
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_EQ(error.find(":0:"), std::string::npos) << error;
    EXPECT_EQ(error.find("bad file"), std::string::npos) << error;
  }
}

TEST(Config, NamesBecomeEnumsAtLoadAndABadNameListsTheAllowedOnes) {
  testing::TempDir dir;
  const MappingConfig c =
      load_config(dir.write("c.yaml", "odometry: gicp\nregistration: icp\nloop_loss: none\n"));
  EXPECT_EQ(c.odometry, OdometryMethod::gicp);
  EXPECT_EQ(c.registration, RegistrationMethod::icp);
  EXPECT_EQ(c.loop_loss, LoopLoss::none);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"odometry: kiss\n", ":1: bad value for 'odometry': must be one of icp, gicp; found 'kiss'"},
      {"voxel_size: 0.3\nregistration: ndt\n",
       ":2: bad value for 'registration': must be one of gicp, icp; found 'ndt'"},
      {"loop_loss: tukey\n",
       ":1: bad value for 'loop_loss': must be one of cauchy, huber, none; found 'tukey'"},
      {"loop_loss: Cauchy\n", "must be one of cauchy, huber, none; found 'Cauchy'"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string path = dir.write("bad.yaml", text);
    const std::string wanted =
        expected[0] == ':' ? path + expected : expected;  // ":LINE: ..." after the file
    EXPECT_NE(error_of(path).find(wanted), std::string::npos) << text << " -> " << error_of(path);
  }
  // An enum holding no named value (a cast in code) is caught by validate, naming the key.
  MappingConfig bad;
  bad.loop_loss = static_cast<LoopLoss>(9);
  try {
    bad.validate();
    ADD_FAILURE() << "an unnamed loop_loss was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loop_loss must be one of cauchy, huber, none"), std::string::npos)
        << e.what();
  }
}

TEST(Config, CommentedYamlGivesEveryKeyItsMeaningUnitRangeAndDefaultAndReadsBack) {
  testing::TempDir dir;
  MappingConfig c;
  c.voxel_size = 0.2;
  c.box_max = Eigen::Vector3d(12.5, 9, 2);
  c.odometry = OdometryMethod::gicp;
  c.loop_closure = false;
  c.loop_loss = LoopLoss::huber;
  c.solver_threads = 2;
  c.loop_sigma_rotation = 0.02;
  const std::string text = to_commented_yaml(c);
  std::istringstream lines(text);
  std::map<std::string, std::pair<std::string, std::string>> line_of;  // key -> (comment above, value)
  std::string before, previous;                                        // the two lines above
  for (std::string line; std::getline(lines, line); before = previous, previous = line) {
    const auto colon = line.find(": ");
    if (line.empty() || line[0] == '#' || colon == std::string::npos) continue;
    line_of[line.substr(0, colon)] = {before + "\n" + previous, line.substr(colon + 2)};
  }
  const MappingConfig defaults;
  const std::vector<ConfigKeyInfo> keys = config_keys();
  ASSERT_EQ(line_of.size(), keys.size()) << text;
  for (const ConfigKeyInfo& info : keys) {
    ASSERT_TRUE(line_of.count(info.key)) << info.key << " missing from\n" << text;
    const auto& [comment, value] = line_of[info.key];
    EXPECT_EQ(comment.rfind("# ", 0), 0u) << info.key << ": no comment above it";
    EXPECT_NE(comment.find(info.meaning), std::string::npos) << comment;
    EXPECT_NE(comment.find(info.range), std::string::npos) << comment;
    const std::string tail = "range: " + info.range + "; default: " + info.default_value;
    EXPECT_TRUE(comment.size() > tail.size() && comment.substr(comment.size() - tail.size()) == tail)
        << comment << "\ndoes not end in " << tail;
    if (!info.unit.empty()) {
      EXPECT_NE(comment.find("\n#   unit: " + info.unit + "; range: "), std::string::npos) << comment;
    }
    EXPECT_FALSE(info.meaning.empty() || info.range.empty() || info.default_value.empty()) << info.key;
  }
  EXPECT_EQ(line_of["voxel_size"].second, "0.2");
  EXPECT_EQ(line_of["box_max"].second, "[12.5, 9, 2]");
  EXPECT_EQ(line_of["odometry"].second, "gicp");
  EXPECT_EQ(line_of["loop_closure"].second, "false");
  EXPECT_EQ(line_of["voxel_size"].first,
            "# keyframe cloud resolution\n#   unit: m; range: [0.01, 10]; default: 0.3");
  EXPECT_EQ(line_of["box_min"].first.substr(line_of["box_min"].first.find("\n")),
            "\n#   unit: m; range: each in [-1000, 0); default: [-10, -10, -1.5]");
  EXPECT_EQ(line_of["max_point_range"].second, "80");
  EXPECT_EQ(line_of["loop_reject_chi2"].second, "100");
  EXPECT_EQ(text.find("9999"), std::string::npos) << text;
  EXPECT_EQ(text.find("0000001"), std::string::npos) << text;
  const MappingConfig back = load_config(dir.write("c.yaml", text));
  EXPECT_EQ(to_yaml(back), to_yaml(c));
  EXPECT_EQ(to_commented_yaml(back), text);
  EXPECT_NE(to_yaml(back), to_yaml(defaults));
}

}  // namespace
}  // namespace topomap::mapping
