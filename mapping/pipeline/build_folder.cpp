#include "mapping/pipeline/build_folder.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace topomap::mapping {

namespace {

/// A manifest entry is a plain file name: never a path that leaves the folder.
bool plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

std::string manifest_text(const std::vector<std::string>& names) {
  nlohmann::json j = {{"written_by", "topomap build"}, {"files", names}};
  return j.dump(2) + "\n";
}

FolderBefore look_at_folder(const std::string& folder, const std::string& manifest) {
  FolderBefore before;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error))
    if (entry.is_regular_file(error)) before.files.insert(entry.path().filename().string());
  std::ifstream in(manifest);
  if (!in) return before;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.value("written_by", "") != "topomap build") return before;
    for (const auto& name : j.at("files"))
      if (name.is_string() && plain_name(name.get<std::string>())) before.earlier_build.insert(name);
  } catch (const std::exception&) {
    before.earlier_build.clear();  // not a manifest of ours: its files are treated as anyone's
  }
  return before;
}

std::string tidy_folder(const std::string& folder, const FolderBefore& before,
                        const std::vector<std::string>& written) {
  const std::set<std::string> ours(written.begin(), written.end());
  std::vector<std::string> replaced, removed, failed, left;
  for (const std::string& name : before.files) {
    if (ours.count(name)) {
      replaced.push_back(name);
    } else if (before.earlier_build.count(name)) {
      std::error_code error;
      if (fs::remove(fs::path(folder) / name, error))
        removed.push_back(name);
      else
        failed.push_back(name + " (" + error.message() + ")");
    } else {
      left.push_back(name);
    }
  }
  std::string text;
  if (!replaced.empty())
    text += folder + ": replaced the " + std::to_string(replaced.size()) + " files of an earlier build\n";
  if (!removed.empty())
    text += folder + ": removed what an earlier build wrote and this one does not: " + joined(removed) + "\n";
  if (!failed.empty())
    text += folder + ": could not remove files of an earlier build: " + joined(failed) + "\n";
  if (!left.empty())
    text +=
        folder + ": left alone " + std::to_string(left.size()) + (left.size() == 1 ? " file" : " files") +
        " that build did not write (made before this run, they may not match the new map): " + joined(left) +
        "\n";
  return text;
}

std::string default_output_folder(const std::string& sequence, std::time_t now) {
  fs::path path = fs::path(sequence).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();  // "seq/" -> "seq"
  std::string name = fs::absolute(path).lexically_normal().filename().string();
  if (name.empty()) name = "sequence";
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d_%H-%M-%S", &local);
  return (fs::path("results") / (name + "_" + stamp)).string();
}

std::string link_latest(const std::string& folder) {
  const fs::path target = fs::path(folder).lexically_normal();
  const fs::path latest = target.parent_path() / "latest";
  std::error_code error;
  const fs::file_status status = fs::symlink_status(latest, error);
  if (fs::exists(status) && !fs::is_symlink(status))
    return latest.string() + " exists and is not a link: left alone\n";
  const fs::path temporary = target.parent_path() / (".latest." + std::to_string(::getpid()));
  fs::remove(temporary, error);
  fs::create_directory_symlink(target.filename(), temporary, error);
  if (!error) fs::rename(temporary, latest, error);  // replaces an earlier link in one step
  if (error) {
    fs::remove(temporary, error);
    return "could not point " + latest.string() + " at " + target.string() + ": " + error.message() + "\n";
  }
  return latest.string() + " -> " + target.filename().string() + "\n";
}

}  // namespace topomap::mapping
