// `topomap SUB --help` for every subcommand: every option that takes a value shows what it is when not
// given (CLI11's "=VALUE", "REQUIRED", or "default: ..." in its description), so that a user never has
// to read the source to learn what a run did with the options left out.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.hpp"
#include "tests/tools/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using topomap::testing::CliRun;

/// One entry of a help listing: the option's first line and its continuation lines, joined.
struct HelpEntry {
  std::string name;  ///< "--out", "sequence"
  std::string opts;  ///< what follows the name before the description: "TEXT:FILE=0 REQUIRED", or ""
  std::string text;  ///< the whole entry
  bool positional = false;
};

/// The entries of the "Positionals:" and "Options:" sections of a CLI11 help text. An entry starts with
/// two spaces and a name; its description follows after two or more spaces or on the next, deeper
/// indented lines.
std::vector<HelpEntry> help_entries(const std::string& help) {
  std::vector<HelpEntry> entries;
  std::istringstream in(help);
  bool inside = false, positional = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "Positionals:" || line == "Options:") {
      inside = true;
      positional = line == "Positionals:";
      continue;
    }
    if (line.empty() || line[0] != ' ') {
      inside = false;
      continue;
    }
    if (!inside) continue;
    if (line.size() > 2 && line[2] != ' ') {
      HelpEntry e;
      e.positional = positional;
      const std::string body = line.substr(2);
      const std::size_t name_end = body.find(' ');
      e.name = body.substr(0, name_end);
      const std::size_t gap = body.find("  ");
      if (name_end != std::string::npos && name_end + 1 < body.size() && body[name_end + 1] != ' ')
        e.opts = body.substr(name_end + 1, gap == std::string::npos ? std::string::npos : gap - name_end - 1);
      e.text = body;
      entries.push_back(e);
    } else if (!entries.empty()) {
      entries.back().text += " " + line.substr(line.find_first_not_of(' '));
    }
  }
  return entries;
}

/// The subcommands that `topomap --help` lists.
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "Subcommands:") {
      inside = true;
    } else if (inside && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (inside && line.empty()) {
      inside = false;
    }
  }
  return names;
}

class CliHelp : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(std::string(TOPOMAP_BINARY_DIR) + "/bin/topomap"))
      GTEST_SKIP() << "no build/bin/topomap (build the topomap target)";
  }
  CliRun run(const std::vector<std::string>& args) const {
    return topomap::testing::run_topomap(args, scratch.path());
  }
  topomap::testing::TempDir scratch;
};

TEST_F(CliHelp, TheParserOfTheseTestsReadsCli11Entries) {
  const auto entries = help_entries(
      "Options:\n"
      "  -h,--help                   Print this help message and exit\n"
      "  --first UINT:FRAME=0        first frame\n"
      "  --poses TEXT:{a,b}=a\n"
      "                              poses\n"
      "  --out TEXT REQUIRED         output folder\n");
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].opts, "");
  EXPECT_EQ(entries[1].name, "--first");
  EXPECT_EQ(entries[1].opts, "UINT:FRAME=0");
  EXPECT_EQ(entries[2].opts, "TEXT:{a,b}=a");
  EXPECT_EQ(entries[2].text, "--poses TEXT:{a,b}=a poses");
  EXPECT_EQ(entries[3].opts, "TEXT REQUIRED");
}

TEST_F(CliHelp, EveryOptionWithAValueShowsItsDefaultOrIsRequired) {
  const CliRun top = run({"--help"});
  ASSERT_EQ(top.exit_code, 0) << top.err;
  const std::vector<std::string> names = subcommands(top.out);
  ASSERT_GE(names.size(), 8u) << top.out;
  std::size_t checked = 0;
  for (const std::string& name : names) {
    const CliRun help = run({name, "--help"});
    ASSERT_EQ(help.exit_code, 0) << name << ": " << help.err;
    const auto entries = help_entries(help.out);
    ASSERT_FALSE(entries.empty()) << name << ":\n" << help.out;
    for (const HelpEntry& e : entries) {
      if (e.opts.empty()) continue;  // a flag: present or not
      ++checked;
      const bool shown = e.opts.find('=') != std::string::npos;  // CLI11's "TYPE=VALUE"
      const bool required = std::regex_search(e.text, std::regex("required", std::regex::icase));
      const bool described = e.text.find("default") != std::string::npos;
      EXPECT_TRUE(shown || required || described)
          << "topomap " << name << " --help: '" << e.name << "' says neither its default nor that it is "
          << "required:\n  " << e.text;
      // A default is a value a user could type, never an unset marker or an empty list.
      EXPECT_EQ(e.opts.find("=[]"), std::string::npos) << name << ": " << e.text;
      EXPECT_EQ(e.opts.find("18446744073709551615"), std::string::npos) << name << ": " << e.text;
    }
  }
  EXPECT_GE(checked, 40u) << "fewer options with a value than the program has";
}

/// Options whose value is a length, a duration or a distance name the unit in their help line.
TEST_F(CliHelp, LengthsAndDurationsNameTheirUnit) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"polytope", "--help"}, "--margin"},          {{"polytope", "--help"}, "--query"},
      {{"corridor", "--help"}, "--box-half"},        {{"pgo", "--help"}, "--time-limit"},
      {{"simulate", "--help"}, "--surface-spacing"}, {{"view", "--help"}, "--path"},
  };
  for (const auto& [args, option] : cases) {
    const CliRun help = run(args);
    bool found = false;
    for (const HelpEntry& e : help_entries(help.out)) {
      if (e.name != option) continue;
      found = true;
      EXPECT_TRUE(std::regex_search(e.text, std::regex(R"(\b(m|s|metres|seconds)\b)"))) << e.text;
    }
    EXPECT_TRUE(found) << args[0] << " has no " << option;
  }
}

}  // namespace
