// The PCD header check: FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, POINTS and DATA, each checked against the
// others and POINTS against the bytes after the header.
#include <algorithm>
#include <cstring>
#include <map>

#include "io/cloud_header_parts.hpp"
#include "io/error.hpp"

namespace topomap::io::detail {

namespace {

/// Values one PCD field may hold per point (PCL's own descriptors have at most a few hundred).
constexpr std::uint64_t kMaxPcdCount = 4096;

struct PcdHeader {
  std::map<std::string, std::size_t> line_of;  ///< keyword -> its line
  std::vector<std::string> fields;
  std::vector<std::uint64_t> sizes, counts;
  std::vector<std::string> types;
  std::uint64_t width = 0, height = 0, points = 0;
  std::string data;
};

void check_lists(const std::string& path, const PcdHeader& h) {
  const std::size_t n = h.fields.size();
  const auto check_length = [&](const char* key, std::size_t length) {
    if (length != n) {
      throw IoError(path, h.line_of.at(key),
                    std::string(key) + " has " + std::to_string(length) + " values, FIELDS names " +
                        std::to_string(n) + " fields");
    }
  };
  check_length("SIZE", h.sizes.size());
  check_length("TYPE", h.types.size());
  check_length("COUNT", h.counts.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t s = h.sizes[k];
    const std::string& t = h.types[k];
    const bool ok = (t == "F" && (s == 4 || s == 8)) ||
                    ((t == "I" || t == "U") && (s == 1 || s == 2 || s == 4 || s == 8));
    if (!ok) {
      throw IoError(path, h.line_of.at("TYPE"),
                    "field '" + h.fields[k] + "' has TYPE " + t + " and SIZE " + std::to_string(s) +
                        ": expected TYPE F with SIZE 4 or 8, or TYPE I or U with SIZE 1, 2, 4 or 8");
    }
    if (h.counts[k] == 0 || h.counts[k] > kMaxPcdCount) {
      throw IoError(path, h.line_of.at("COUNT"),
                    "field '" + h.fields[k] + "' has COUNT " + std::to_string(h.counts[k]) +
                        ": expected 1 to " + std::to_string(kMaxPcdCount));
    }
  }
  for (const char* axis : {"x", "y", "z"}) {
    const auto uses = std::count(h.fields.begin(), h.fields.end(), axis);
    if (uses != 1) {
      throw IoError(path, h.line_of.at("FIELDS"),
                    std::string("FIELDS names '") + axis + "' " + std::to_string(uses) +
                        " times: expected exactly once");
    }
    const std::size_t k =
        static_cast<std::size_t>(std::find(h.fields.begin(), h.fields.end(), axis) - h.fields.begin());
    if (h.counts[k] != 1) {
      throw IoError(path, h.line_of.at("COUNT"),
                    std::string("field '") + axis + "' has COUNT " + std::to_string(h.counts[k]) +
                        ": a coordinate is one number, expected COUNT 1");
    }
  }
}

/// POINTS against the bytes after the header, for each DATA encoding.
void check_data_size(std::istream& in, const std::string& path, const PcdHeader& h, const DataSpan& data) {
  std::uint64_t record = 0, values = 0;
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    record = saturating_add(record, saturating_mul(h.sizes[k], h.counts[k]));
    values = saturating_add(values, h.counts[k]);
  }
  const std::size_t line = h.line_of.at("POINTS");
  const std::string claim = "POINTS " + std::to_string(h.points);
  if (h.data == "ascii") {
    const std::uint64_t needed = min_ascii_bytes(h.points, values);
    if (needed > data.bytes)
      throw IoError(
          path, line,
          too_short_message(claim + " of " + std::to_string(values) + " ascii numbers each", needed, data));
  } else if (h.data == "binary") {
    const std::uint64_t needed = saturating_mul(h.points, record);
    if (needed > data.bytes)
      throw IoError(path, line,
                    too_short_message(claim + " of " + std::to_string(record) + " bytes each", needed, data));
  } else {  // binary_compressed: uint32 compressed size, uint32 uncompressed size, then the LZF stream
    if (data.bytes < 8)
      throw IoError(path, h.line_of.at("DATA"), too_short_message("DATA binary_compressed sizes", 8, data));
    char sizes[8];
    in.read(sizes, 8);
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, sizes, 4);
    std::memcpy(&uncompressed, sizes + 4, 4);
    const std::uint64_t expected = saturating_mul(h.points, record);
    if (uncompressed != expected) {
      throw IoError(path, line,
                    claim + " of " + std::to_string(record) + " bytes each are " + std::to_string(expected) +
                        " bytes, but the compressed block says it unpacks to " +
                        std::to_string(uncompressed));
    }
    if (compressed > data.bytes - 8)
      throw IoError(path, h.line_of.at("DATA"),
                    too_short_message("a compressed block of " + std::to_string(compressed) + " bytes",
                                      compressed + 8, data));
    if (expected > saturating_mul(compressed, kMaxLzfExpansion)) {
      throw IoError(path, line,
                    claim + " of " + std::to_string(record) + " bytes each cannot come from " +
                        std::to_string(compressed) + " compressed bytes (LZF expands at most " +
                        std::to_string(kMaxLzfExpansion) + " times)");
    }
  }
}

}  // namespace

CloudHeader check_pcd_header(std::istream& in, const std::string& path, std::uint64_t file_size) {
  PcdHeader h;
  HeaderLine line;
  while (line.number < kMaxHeaderLines && read_header_line(in, line, path)) {
    const std::vector<std::string> words = split_words(line.text);
    if (words.empty() || words[0][0] == '#') continue;
    std::string key = words[0] == "COLUMNS" ? "FIELDS" : words[0];
    const std::vector<std::string> values(words.begin() + 1, words.end());
    const auto one_count = [&]() {
      if (values.size() != 1)
        throw IoError(path, line.number,
                      key + ": expected one number, found " + std::to_string(values.size()));
      return parse_count(values[0], path, line.number, key);
    };
    if (!h.line_of.emplace(key, line.number).second && key != "VERSION" && key != "VIEWPOINT") {
      throw IoError(path, line.number,
                    "second " + key + " line (the first is line " + std::to_string(h.line_of[key]) + ")");
    }
    if (key == "FIELDS") {
      h.fields = values;
    } else if (key == "SIZE") {
      for (const auto& v : values) h.sizes.push_back(parse_count(v, path, line.number, "SIZE"));
    } else if (key == "TYPE") {
      h.types = values;
    } else if (key == "COUNT") {
      for (const auto& v : values) h.counts.push_back(parse_count(v, path, line.number, "COUNT"));
    } else if (key == "WIDTH") {
      h.width = one_count();
    } else if (key == "HEIGHT") {
      h.height = one_count();
    } else if (key == "POINTS") {
      h.points = one_count();
    } else if (key == "DATA") {
      h.data = values.empty() ? "" : values[0];
      if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed") {
        throw IoError(path, line.number,
                      "DATA '" + h.data + "': expected ascii, binary or binary_compressed");
      }
      for (const char* required : {"FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "POINTS"}) {
        if (!h.line_of.count(required))
          throw IoError(path, line.number, std::string("header ends without '") + required + "'");
      }
      check_lists(path, h);
      if (saturating_mul(h.width, h.height) != h.points) {
        throw IoError(path, h.line_of.at("POINTS"),
                      "POINTS " + std::to_string(h.points) + " is not WIDTH x HEIGHT = " +
                          std::to_string(h.width) + " x " + std::to_string(h.height));
      }
      const DataSpan data{file_size - std::min(file_size, line.end_offset), file_size};
      check_data_size(in, path, h, data);
      CloudHeader out;
      out.points = h.points;
      out.header_bytes = line.end_offset;
      out.header_lines = line.number;
      out.binary = h.data != "ascii";
      out.compressed = h.data == "binary_compressed";
      out.elements.push_back({"point", h.points, h.line_of.at("POINTS"), {}});
      for (std::size_t k = 0; k < h.fields.size(); ++k) {
        const ScalarType type{h.types[k][0], static_cast<std::uint8_t>(h.sizes[k])};
        for (std::uint64_t c = 0; c < h.counts[k]; ++c)
          out.elements[0].properties.push_back({h.fields[k], type, false, {}, c, h.counts[k]});
      }
      return out;
    }
  }
  throw IoError(
      path, "no 'DATA' line within the first " + std::to_string(kMaxHeaderLines) + " lines: not a PCD file");
}

}  // namespace topomap::io::detail
