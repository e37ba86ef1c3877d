// The PLY header check: format, elements and their properties, and every element's count against the bytes
// after the header (PCL reads the elements in order, so all of them count, not only the vertices).
#include <algorithm>
#include <map>

#include "io/cloud_header_parts.hpp"
#include "io/error.hpp"

namespace topomap::io::detail {

namespace {

/// Bytes of a PLY scalar type, or 0 for a name that is not one.
std::uint64_t ply_type_size(const std::string& type) {
  static const std::map<std::string, std::uint64_t> sizes = {
      {"char", 1},   {"int8", 1},    {"uchar", 1},  {"uint8", 1},  {"short", 2}, {"int16", 2},
      {"ushort", 2}, {"uint16", 2},  {"int", 4},    {"int32", 4},  {"uint", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::uint64_t min_record_bytes = 0;  ///< scalars, plus the count of each list (a list may be empty)
  std::uint64_t values = 0;            ///< ascii numbers per record at least (a list has its count)
  std::vector<std::string> scalars;    ///< names of the scalar properties
};

std::uint64_t checked_type(const std::string& type, const std::string& path, const HeaderLine& line) {
  const std::uint64_t size = ply_type_size(type);
  if (size == 0) {
    throw IoError(
        path, line.number,
        "property type '" + type.substr(0, 40) +
            "': expected char, uchar, short, ushort, int, uint, float, double or int8, uint8, int16, "
            "uint16, int32, uint32, float32, float64");
  }
  return size;
}

void add_property(const std::vector<std::string>& words, const std::string& path, const HeaderLine& line,
                  std::vector<PlyElement>& elements) {
  if (elements.empty()) throw IoError(path, line.number, "property before any 'element' line");
  PlyElement& e = elements.back();
  const bool list = words.size() >= 2 && words[1] == "list";
  if (words.size() != (list ? 5u : 3u)) {
    throw IoError(
        path, line.number,
        list ? "expected 'property list COUNT_TYPE ITEM_TYPE NAME'" : "expected 'property TYPE NAME'");
  }
  const std::uint64_t size = checked_type(words[list ? 2 : 1], path, line);
  if (list) checked_type(words[3], path, line);
  const std::string& name = words.back();
  if (!list && std::count(e.scalars.begin(), e.scalars.end(), name) != 0)
    throw IoError(path, line.number, "element " + e.name + " has a second property '" + name + "'");
  if (!list) e.scalars.push_back(name);
  e.min_record_bytes += size;
  e.values += 1;
}

void check_vertices(const std::vector<PlyElement>& elements, const std::string& path, std::size_t end_line) {
  const auto vertex =
      std::find_if(elements.begin(), elements.end(), [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == elements.end()) throw IoError(path, end_line, "header ends without 'element vertex'");
  for (const char* axis : {"x", "y", "z"}) {
    if (std::count(vertex->scalars.begin(), vertex->scalars.end(), axis) == 0) {
      throw IoError(path, vertex->line,
                    std::string("element vertex has no scalar property '") + axis + "' (a coordinate)");
    }
  }
}

void check_data_size(const std::vector<PlyElement>& elements, bool binary, const std::string& path,
                     const DataSpan& data) {
  std::uint64_t needed = 0;
  for (const PlyElement& e : elements) {
    const std::uint64_t own =
        binary ? saturating_mul(e.count, e.min_record_bytes) : min_ascii_bytes(e.count, e.values);
    needed = saturating_add(needed, own);
    if (needed > data.bytes) {
      const std::string what = binary ? std::to_string(e.min_record_bytes) + " bytes"
                                      : std::to_string(e.values) + " ascii numbers";
      throw IoError(path, e.line,
                    too_short_message("element " + e.name + " " + std::to_string(e.count) +
                                          " (records of at least " + what + ") and the elements before it",
                                      needed, data));
    }
  }
}

}  // namespace

CloudHeader check_ply_header(std::istream& in, const std::string& path, std::uint64_t file_size) {
  HeaderLine line;
  std::vector<PlyElement> elements;
  std::string format;
  while (line.number < kMaxHeaderLines && read_header_line(in, line, path)) {
    const std::vector<std::string> words = split_words(line.text);
    const std::string key = words.empty() ? "" : words[0];
    if (line.number == 1) {
      if (key != "ply" || words.size() != 1)
        throw IoError(path, 1, "not a PLY file (first line is not 'ply')");
      continue;
    }
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (!format.empty()) throw IoError(path, line.number, "second 'format' line");
      format = words.size() == 3 ? words[1] : "";
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        throw IoError(path, line.number,
                      "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      }
    } else if (key == "element") {
      if (words.size() != 3) throw IoError(path, line.number, "expected 'element NAME COUNT'");
      for (const PlyElement& e : elements) {
        if (e.name == words[1]) throw IoError(path, line.number, "second 'element " + words[1] + "'");
      }
      elements.push_back(
          {words[1], parse_count(words[2], path, line.number, "element " + words[1]), line.number, 0, 0, {}});
    } else if (key == "property") {
      add_property(words, path, line, elements);
    } else if (key == "end_header") {
      if (format.empty()) throw IoError(path, line.number, "header ends without 'format'");
      check_vertices(elements, path, line.number);
      const DataSpan data{file_size - std::min(file_size, line.end_offset), file_size};
      check_data_size(elements, format != "ascii", path, data);
      const auto vertex = std::find_if(elements.begin(), elements.end(),
                                       [](const PlyElement& e) { return e.name == "vertex"; });
      return CloudHeader{vertex->count, line.end_offset, format != "ascii"};
    } else {
      throw IoError(path, line.number,
                    "unknown header keyword '" + key.substr(0, 40) +
                        "': expected format, comment, obj_info, element, property or end_header");
    }
  }
  throw IoError(path, "no 'end_header' line within the first " + std::to_string(kMaxHeaderLines) +
                          " lines: not a PLY file");
}

}  // namespace topomap::io::detail
