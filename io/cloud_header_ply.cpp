// The PLY header check: format, elements and their properties, and every element's count against the bytes
// after the header (PCL reads the elements in order, so all of them count, not only the vertices).
#include <algorithm>
#include <map>

#include "io/cloud_header_parts.hpp"
#include "io/error.hpp"

namespace topomap::io::detail {

namespace {

/// A PLY scalar type by name (kind 0 for a name that is not one).
ScalarType ply_type(const std::string& name) {
  static const std::map<std::string, ScalarType> types = {
      {"char", {'I', 1}},  {"int8", {'I', 1}},    {"uchar", {'U', 1}},  {"uint8", {'U', 1}},
      {"short", {'I', 2}}, {"int16", {'I', 2}},   {"ushort", {'U', 2}}, {"uint16", {'U', 2}},
      {"int", {'I', 4}},   {"int32", {'I', 4}},   {"uint", {'U', 4}},   {"uint32", {'U', 4}},
      {"float", {'F', 4}}, {"float32", {'F', 4}}, {"double", {'F', 8}}, {"float64", {'F', 8}}};
  const auto it = types.find(name);
  return it == types.end() ? ScalarType{0, 0} : it->second;
}

ScalarType checked_type(const std::string& name, const std::string& path, const HeaderLine& line) {
  const ScalarType type = ply_type(name);
  if (type.kind == 0) {
    throw IoError(
        path, line.number,
        "property type '" + name.substr(0, 40) +
            "': expected char, uchar, short, ushort, int, uint, float, double or int8, uint8, int16, "
            "uint16, int32, uint32, float32, float64");
  }
  return type;
}

void add_property(const std::vector<std::string>& words, const std::string& path, const HeaderLine& line,
                  std::vector<Element>& elements) {
  if (elements.empty()) throw IoError(path, line.number, "property before any 'element' line");
  Element& e = elements.back();
  const bool list = words.size() >= 2 && words[1] == "list";
  if (words.size() != (list ? 5u : 3u)) {
    throw IoError(
        path, line.number,
        list ? "expected 'property list COUNT_TYPE ITEM_TYPE NAME'" : "expected 'property TYPE NAME'");
  }
  Property p;
  p.name = words.back();
  p.list = list;
  if (list) {
    p.count_type = checked_type(words[2], path, line);
    if (p.count_type.kind == 'F')
      throw IoError(path, line.number, "a list's length type is " + words[2] + ": expected an integer type");
  }
  p.type = checked_type(words[list ? 3 : 1], path, line);
  for (const Property& q : e.properties) {
    if (q.name == p.name)
      throw IoError(path, line.number, "element " + e.name + " has a second property '" + p.name + "'");
  }
  e.properties.push_back(p);
}

void check_vertices(const Element& vertex, const std::string& path) {
  for (const char* axis : {"x", "y", "z"}) {
    const auto it = std::find_if(vertex.properties.begin(), vertex.properties.end(),
                                 [&](const Property& p) { return p.name == axis; });
    if (it == vertex.properties.end() || it->list) {
      throw IoError(path, vertex.line,
                    std::string("element vertex has no scalar property '") + axis + "' (a coordinate)");
    }
  }
}

void check_data_size(const std::vector<Element>& elements, bool binary, const std::string& path,
                     const DataSpan& data) {
  std::uint64_t needed = 0;
  for (const Element& e : elements) {
    // A list may be empty: it takes its length only.
    std::uint64_t record_bytes = 0;
    for (const Property& p : e.properties) record_bytes += p.list ? p.count_type.bytes : p.type.bytes;
    const std::uint64_t own =
        binary ? saturating_mul(e.count, record_bytes) : min_ascii_bytes(e.count, e.properties.size());
    needed = saturating_add(needed, own);
    if (needed > data.bytes) {
      const std::string what = binary ? std::to_string(record_bytes) + " bytes"
                                      : std::to_string(e.properties.size()) + " ascii numbers";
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
  std::vector<Element> elements;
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
      for (const Element& e : elements) {
        if (e.name == words[1]) throw IoError(path, line.number, "second 'element " + words[1] + "'");
      }
      elements.push_back(
          {words[1], parse_count(words[2], path, line.number, "element " + words[1]), line.number, {}});
    } else if (key == "property") {
      add_property(words, path, line, elements);
    } else if (key == "end_header") {
      if (format.empty()) throw IoError(path, line.number, "header ends without 'format'");
      const auto vertex =
          std::find_if(elements.begin(), elements.end(), [](const Element& e) { return e.name == "vertex"; });
      if (vertex == elements.end()) throw IoError(path, line.number, "header ends without 'element vertex'");
      check_vertices(*vertex, path);
      const DataSpan data{file_size - std::min(file_size, line.end_offset), file_size};
      check_data_size(elements, format != "ascii", path, data);
      const auto index = static_cast<std::size_t>(vertex - elements.begin());
      CloudHeader out;
      out.points = vertex->count;
      out.header_bytes = line.end_offset;
      out.header_lines = line.number;
      out.binary = format != "ascii";
      out.big_endian = format == "binary_big_endian";
      out.ply = true;
      out.elements = std::move(elements);
      out.points_element = index;
      return out;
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
