// The mapping configuration: YAML round trip and errors that name the file, line and key.
#include "mapping/config.hpp"

#include <gtest/gtest.h>

#include <fstream>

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
  c.loop_loss = "huber";
  c.loop_closure = false;
  const std::string path = dir.write("c.yaml", to_yaml(c));
  const MappingConfig back = load_config(path);
  EXPECT_EQ(back.voxel_size, 0.125);
  EXPECT_EQ(back.box_min, c.box_min);
  EXPECT_EQ(back.loop_loss, "huber");
  EXPECT_FALSE(back.loop_closure);
  EXPECT_EQ(to_yaml(back), to_yaml(c));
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
  EXPECT_NE(error_of(invalid).find("voxel_size must be > 0"), std::string::npos) << error_of(invalid);
  const std::string box = dir.write("b.yaml", "box_min: [1, 2]\n");
  EXPECT_NE(error_of(box).find("box_min"), std::string::npos);
  const std::string syntax = dir.write("s.yaml", "a: [1, 2\n");
  EXPECT_NE(error_of(syntax).find(syntax + ":"), std::string::npos);
}

}  // namespace
}  // namespace topomap::mapping
