// docs/config.md is the configuration's contract: its tables must list exactly the keys of the code's one
// table (mapping/config/config_keys.cpp), in the same order, with the same default, unit and valid range. A
// key added, removed, renamed or given another default or range without the document fails here.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mapping/config/config.hpp"

namespace topomap::mapping {
namespace {

struct DocRow {
  std::string key, default_value, unit, range, meaning;
  int line = 0;
};

/// The rows "| `key` | default | unit | range | meaning |" of docs/config.md, in order.
std::vector<DocRow> documented_keys() {
  const std::string path = std::string(TOPOMAP_SOURCE_DIR) + "/docs/config.md";
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::vector<DocRow> rows;
  const std::regex row(R"(^\| `([a-z_0-9]+)` \| (.*) \| (.*) \| (.*) \| (.*) \|$)");
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::smatch m;
    if (!std::regex_match(line, m, row)) {
      EXPECT_NE(line.rfind("| `", 0), 0u) << "docs/config.md:" << number << ": a key row not in the "
                                          << "form | `key` | default | unit | range | meaning |: " << line;
      continue;
    }
    rows.push_back({m[1], m[2], m[3] == "-" ? "" : m[3].str(), m[4], m[5], number});
  }
  return rows;
}

TEST(ConfigDoc, TheDocumentListsExactlyTheKeysOfTheCodeInItsOrder) {
  const std::vector<DocRow> doc = documented_keys();
  const std::vector<ConfigKeyInfo> code = config_keys();
  ASSERT_GE(code.size(), 40u);
  std::set<std::string> doc_keys, code_keys;
  for (const DocRow& r : doc) EXPECT_TRUE(doc_keys.insert(r.key).second) << r.key << " documented twice";
  for (const ConfigKeyInfo& k : code) code_keys.insert(k.key);
  for (const std::string& key : code_keys)
    EXPECT_TRUE(doc_keys.count(key)) << "docs/config.md does not document the key " << key;
  for (const std::string& key : doc_keys)
    EXPECT_TRUE(code_keys.count(key))
        << "docs/config.md documents " << key << ", which the code does not have";
  ASSERT_EQ(doc.size(), code.size());
  for (std::size_t i = 0; i < code.size(); ++i) EXPECT_EQ(doc[i].key, code[i].key) << "row " << i;
}

TEST(ConfigDoc, EachRowGivesTheCodesDefaultUnitAndRange) {
  const std::vector<DocRow> doc = documented_keys();
  for (const ConfigKeyInfo& k : config_keys()) {
    const DocRow* row = nullptr;
    for (const DocRow& r : doc)
      if (r.key == k.key) row = &r;
    if (row == nullptr) continue;  // reported by the test above
    const std::string where = "docs/config.md:" + std::to_string(row->line) + ": " + k.key;
    EXPECT_EQ(row->default_value, k.default_value) << where << ": default";
    EXPECT_EQ(row->unit, k.unit) << where << ": unit";
    EXPECT_EQ(row->range, k.range) << where << ": valid range";
    EXPECT_FALSE(row->meaning.empty()) << where << ": no meaning";
  }
}

/// The parser above would pass on a document without rows: it must read the form the page uses.
TEST(ConfigDoc, TheRowParserReadsTheVoxelSizeRow) {
  bool found = false;
  for (const DocRow& r : documented_keys())
    if (r.key == "voxel_size") {
      found = true;
      EXPECT_EQ(r.default_value, "0.3");
      EXPECT_EQ(r.unit, "m");
      EXPECT_EQ(r.range, "[0.01, 10]");
    }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace topomap::mapping
