// `topomap polytope` as the issue specifies: reads a cloud, prints the JSON keys, reports errors clearly.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kProgram = std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap";

/// Runs the command; returns its exit code and what it printed on stdout and stderr.
int run(const std::string& args, std::string& out, std::string& err) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path out_file = dir / "topomap_polytope_test.out", err_file = dir / "topomap_polytope_test.err";
  const int status = std::system(
      (kProgram + " polytope " + args + " > " + out_file.string() + " 2> " + err_file.string()).c_str());
  std::ostringstream o, e;
  o << std::ifstream(out_file).rdbuf();
  e << std::ifstream(err_file).rdbuf();
  out = o.str();
  err = e.str();
  return WEXITSTATUS(status);
}

fs::path write_cloud(const std::string& name, bool point_at_query) {
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream file(path);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-9.0, 9.0);
  for (int i = 0; i < 2000; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z > 4.0) file << x << ' ' << y << ' ' << z << '\n';
  }
  if (point_at_query) file << "1 2 0.5\n";
  return path;
}

TEST(PolytopeCommand, JsonHasTheIssuesKeysAndNothingInside) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path cloud = write_cloud("topomap_polytope_test.xyz", false);
  const fs::path ply = fs::temp_directory_path() / "topomap_polytope_test.ply";
  std::string out, err;
  ASSERT_EQ(
      run("--cloud " + cloud.string() + " --repeat 3 --margin 0.1 --json --ply " + ply.string(), out, err), 0)
      << err;
  const nlohmann::json r = nlohmann::json::parse(out);
  for (const char* key : {"volume", "planes", "points_inside", "query_inside", "median_ms"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_GT(r["volume"].get<double>(), 4.0 / 3.0 * 3.14159 * 8.0 * 0.5);
  EXPECT_EQ(r["points_inside"].get<int>(), 0);
  EXPECT_TRUE(r["query_inside"].get<bool>());
  EXPECT_GE(r["planes"].get<int>(), 4);
  std::ifstream ply_file(ply);
  std::string magic;
  ply_file >> magic;
  EXPECT_EQ(magic, "ply");
}

TEST(PolytopeCommand, PointAtTheQueryIsAnErrorThatSaysHowClose) {
  if (!fs::exists(kProgram)) GTEST_SKIP() << "no " << kProgram << " (build the topomap target)";
  const fs::path cloud = write_cloud("topomap_polytope_test_at_query.xyz", true);
  std::string out, err;
  EXPECT_EQ(run("--cloud " + cloud.string() + " --query 1 2 0.5", out, err), 1);
  EXPECT_NE(err.find("0 m from the query"), std::string::npos) << err;
  EXPECT_EQ(run("--cloud " + cloud.string() + " --mode huge", out, err), 1);
  EXPECT_NE(err.find("--mode must be paper or large"), std::string::npos) << err;
}

}  // namespace
