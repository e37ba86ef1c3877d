#pragma once
/// \file
/// Test helpers shared by all test programs: a scratch folder removed at scope exit, and the
/// location of the read-only shared data.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace topomap::testing {

/// A fresh folder under the system temp dir, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("topomap_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

  /// Writes `content` to `name` and returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    std::filesystem::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name, std::ios::binary) << content;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

/// Path inside ../shared (TOPOMAP_SHARED_DIR), or empty when that file or folder is absent.
inline std::string shared_path(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(TOPOMAP_SHARED_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

}  // namespace topomap::testing

/// Skips the current test with a message when `relative` is not in the shared data folder.
#define TOPOMAP_REQUIRE_SHARED(var, relative)                        \
  const std::string var = ::topomap::testing::shared_path(relative); \
  if (var.empty()) GTEST_SKIP() << "shared data absent: " << TOPOMAP_SHARED_DIR << "/" << relative
