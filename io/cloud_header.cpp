#include "io/cloud_header.hpp"

#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "io/cloud_header_parts.hpp"
#include "io/error.hpp"

namespace topomap::io::detail {

bool read_header_line(std::istream& in, HeaderLine& line, const std::string& path) {
  line.text.clear();
  ++line.number;
  bool any = false;
  char c = 0;
  while (in.get(c)) {
    any = true;
    ++line.end_offset;
    if (c == '\n') break;
    if (line.text.size() >= kMaxHeaderLineChars) {
      throw IoError(path, line.number,
                    "header line longer than " + std::to_string(kMaxHeaderLineChars) +
                        " characters: not a PCD or PLY header");
    }
    line.text.push_back(c);
  }
  if (!line.text.empty() && line.text.back() == '\r') line.text.pop_back();
  return any;
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    std::size_t end = i;
    while (end < text.size() && text[end] != ' ' && text[end] != '\t') ++end;
    if (end > i) words.push_back(text.substr(i, end - i));
    i = end;
  }
  return words;
}

std::uint64_t parse_count(const std::string& word, const std::string& path, std::size_t line,
                          const std::string& what) {
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || ptr != word.data() + word.size()) {
    throw IoError(path, line,
                  what + ": expected a whole number of at most " +
                      std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", found '" +
                      word.substr(0, 40) + "'");
  }
  return value;
}

std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
    return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return b > std::numeric_limits<std::uint64_t>::max() - a ? std::numeric_limits<std::uint64_t>::max()
                                                           : a + b;
}

std::uint64_t min_ascii_bytes(std::uint64_t records, std::uint64_t values_per_record) {
  const std::uint64_t values = saturating_mul(records, values_per_record);
  // The last value of the file needs no separator after it.
  return values == 0 ? 0 : saturating_mul(values, kMinAsciiBytesPerValue) - 1;
}

std::string too_short_message(const std::string& claim, std::uint64_t needed, const DataSpan& data) {
  return claim + " need at least " + std::to_string(needed) + " bytes of data, but the file has " +
         std::to_string(data.bytes) + " after its header (file size " + std::to_string(data.file_size) +
         " bytes): the header claims more points than the file holds";
}

PointColumns find_point_columns(const Element& e) {
  PointColumns c;
  long k = 0;
  for (const Property& p : e.properties) {
    if (!p.list) {
      for (int a = 0; a < 3; ++a) {
        if (p.name.size() == 1 && p.name[0] == 'x' + a && c.axis[a] < 0) c.axis[a] = k;
      }
      if (p.name == "intensity" && c.intensity < 0) c.intensity = k;
    }
    ++k;
  }
  return c;
}

CloudHeader check_cloud_header(const std::string& path, bool is_ply) {
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) throw IoError(path, "cannot read the file size: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "cannot open for reading");
  return is_ply ? check_ply_header(in, path, file_size) : check_pcd_header(in, path, file_size);
}

}  // namespace topomap::io::detail
