// docs/formats.md is the map file's contract: its tables must say what the code writes. This test reads
// the document and compares its format version, preamble and block-record table with the code's constants
// (a record that grew without the document, or the version, changing fails here).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "mapping/mapfile/map_file.hpp"
#include "mapping/mapfile/map_file_layout.hpp"

namespace topomap::mapping {
namespace {

std::string formats_md() {
  const std::string path = std::string(TOPOMAP_SOURCE_DIR) + "/docs/formats.md";
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The "### Blocks" table of the map file's section: block name -> record bytes.
std::map<std::string, std::size_t> documented_records(const std::string& doc) {
  const std::size_t begin = doc.find("### Blocks");
  const std::size_t end = doc.find("\n### ", begin + 1);
  EXPECT_NE(begin, std::string::npos) << "no '### Blocks' section";
  const std::string section = doc.substr(begin, end - begin);
  std::map<std::string, std::size_t> rows;
  const std::regex row(R"(\n\| `([a-z_]+)` \| (\d+) \|)");
  for (auto it = std::sregex_iterator(section.begin(), section.end(), row); it != std::sregex_iterator();
       ++it)
    rows[(*it)[1]] = std::stoul((*it)[2]);
  return rows;
}

TEST(MapFileFormatDoc, BlockTableMatchesTheRecordSizesInTheCode) {
  const auto rows = documented_records(formats_md());
  EXPECT_EQ(rows.size(), static_cast<std::size_t>(map_file::kBlockCount));
  for (int b = 0; b < map_file::kBlockCount; ++b) {
    const auto found = rows.find(map_file::kBlockNames[b]);
    ASSERT_NE(found, rows.end()) << "block " << map_file::kBlockNames[b] << " is not in docs/formats.md";
    EXPECT_EQ(found->second, map_file::kRecordBytes[b]) << "record bytes of " << map_file::kBlockNames[b];
  }
}

TEST(MapFileFormatDoc, VersionAndPreambleMatchTheCode) {
  const std::string doc = formats_md();
  EXPECT_NE(doc.find("u32 format version (this document: **" + std::to_string(kMapFileVersion) + "**)"),
            std::string::npos)
      << "docs/formats.md does not document version " << kMapFileVersion;
  const std::string checksum_row = "| " + std::to_string(map_file::kHeaderChecksumAt) + "-" +
                                   std::to_string(map_file::kPreambleBytes - 1) + " | u64 checksum";
  EXPECT_NE(doc.find(checksum_row), std::string::npos) << checksum_row;
  EXPECT_NE(doc.find("| " + std::to_string(map_file::kPreambleBytes) + " .. "), std::string::npos)
      << "the header's start";
  EXPECT_NE(doc.find("\"version\": " + std::to_string(kMapFileVersion)), std::string::npos)
      << "the header example";
}

TEST(MapFileFormatDoc, PlaneKindsAreAllDocumented) {
  const std::string doc = formats_md();
  EXPECT_NE(doc.find("0 box, 1 facet, 2 axis, 3 ray, 4 fixed"), std::string::npos);
  EXPECT_EQ(static_cast<int>(PlaneRef::Kind::fixed), 4) << "a new plane kind needs the document too";
}

}  // namespace
}  // namespace topomap::mapping
