#pragma once
/// \file
/// The output folder of `topomap build` as a whole: the manifest of the files a build writes
/// (OUT/manifest.json), what a new build does to an earlier one's files (replaces them, removes those it
/// no longer writes, and leaves every other file alone, naming it), and the default folder
/// `results/<sequence>_<date-time>/` with its `results/latest` link (as KISS-ICP does).

#include <ctime>
#include <set>
#include <string>
#include <vector>

namespace topomap::mapping {

/// The content of OUT/manifest.json for `names` (file names in OUT).
std::string manifest_text(const std::vector<std::string>& names);

/// What is in an output folder before a build writes: its regular files, and the files an earlier
/// build's manifest lists (plain names only; a manifest that cannot be read lists none).
struct FolderBefore {
  std::set<std::string> files;
  std::set<std::string> earlier_build;
};
FolderBefore look_at_folder(const std::string& folder, const std::string& manifest);

/// After a successful write of `written` (file names): removes the files the earlier build wrote and this
/// one does not, and returns the lines that say what happened to the folder's earlier content ("" when
/// it held nothing). Files no build wrote are never touched: they are named, as they may not match the
/// new map (a view exported from the previous one).
std::string tidy_folder(const std::string& folder, const FolderBefore& before,
                        const std::vector<std::string>& written);

/// `results/<sequence folder name>_<YYYY-MM-DD_HH-MM-SS>` (local time `now`), relative to the working
/// folder.
std::string default_output_folder(const std::string& sequence, std::time_t now);

/// Points `results/latest` at `folder` (a relative link to its name), replacing an earlier link in one
/// rename. Returns what it did, or why it left `latest` alone (a file or folder that is not a link).
std::string link_latest(const std::string& folder);

}  // namespace topomap::mapping
