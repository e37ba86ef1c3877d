#include "io/cloud_ascii.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "io/error.hpp"

namespace topomap::io::detail {

namespace {

std::string type_name(const ScalarType& t) {
  if (t.kind == 'F') return std::to_string(t.bytes) + "-byte float";
  return std::to_string(t.bytes) + "-byte " + (t.kind == 'I' ? "signed" : "unsigned") + " integer";
}

/// One ascii value of type `t`, or nothing when the token is not such a number (or is out of its range).
bool parse_value(std::string_view token, const ScalarType& t, double& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);  // from_chars takes no leading '+'
  const char* end = token.data() + token.size();
  if (t.kind == 'F') {
    const auto [ptr, ec] = std::from_chars(token.data(), end, value);
    if (ec != std::errc() || ptr != end) return false;
    return t.bytes == 8 || !std::isfinite(value) || std::abs(value) <= std::numeric_limits<float>::max();
  }
  const unsigned bits = 8u * t.bytes;
  if (t.kind == 'I') {
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), end, v);
    if (ec != std::errc() || ptr != end) return false;
    const std::int64_t limit =
        bits == 64 ? std::numeric_limits<std::int64_t>::max() : (std::int64_t{1} << (bits - 1)) - 1;
    if (v > limit || v < -limit - 1) return false;
    value = static_cast<double>(v);
    return true;
  }
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), end, v);
  if (ec != std::errc() || ptr != end) return false;
  if (bits < 64 && v > (std::uint64_t{1} << bits) - 1) return false;
  value = static_cast<double>(v);
  return true;
}

std::vector<std::string_view> split(std::string_view text) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (i < text.size()) {
    while (i < text.size() && space(text[i])) ++i;
    std::size_t end = i;
    while (end < text.size() && !space(text[end])) ++end;
    if (end > i) tokens.push_back(text.substr(i, end - i));
    i = end;
  }
  return tokens;
}

/// Reads lines, counting them, skipping blank ones.
class Lines {
 public:
  Lines(const std::string& path, const CloudHeader& header)
      : in_(path, std::ios::binary), number_(header.header_lines) {
    in_.seekg(static_cast<std::streamoff>(header.header_bytes));
    if (!in_) throw IoError(path, "cannot read the data after the header");
  }
  /// The next non-blank line's tokens; false at the end of the file.
  bool next(std::vector<std::string_view>& tokens) {
    while (std::getline(in_, text_)) {
      ++number_;
      tokens = split(text_);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  std::size_t number() const { return number_; }

 private:
  std::ifstream in_;
  std::string text_;
  std::size_t number_;
};

}  // namespace

PointCloud read_ascii_cloud(const std::string& path, const CloudHeader& header) {
  Lines lines(path, header);
  PointCloud cloud;
  std::vector<std::string_view> tokens;
  std::vector<double> values;
  for (std::size_t index = 0; index < header.elements.size(); ++index) {
    const Element& e = header.elements[index];
    const bool points = index == header.points_element;
    const PointColumns columns = find_point_columns(e);
    for (std::uint64_t r = 0; r < e.count; ++r) {
      // Messages are made only when thrown: a cloud has millions of values.
      const auto record = [&] {
        return e.name + " " + std::to_string(r + 1) + " of " + std::to_string(e.count);
      };
      if (!lines.next(tokens)) {
        throw IoError(path, lines.number(),
                      "the file ends before " + record() + " (element declared on line " +
                          std::to_string(e.line) + "): the header claims more records than the file holds");
      }
      values.clear();
      std::size_t t = 0;
      for (const Property& p : e.properties) {
        // part: 0 the property's value, 1 a list's length, 2 a list's item.
        const auto take = [&](const ScalarType& type, int part) {
          const auto what = [&] {
            const char* kinds[] = {"property '", "the length of list '", "item of list '"};
            return kinds[part] + p.name + "'";
          };
          if (t >= tokens.size()) {
            throw IoError(path, lines.number(),
                          record() + ": the line ends before " + what() + " (found " +
                              std::to_string(tokens.size()) + " values)");
          }
          double v = 0.0;
          if (!parse_value(tokens[t], type, v)) {
            throw IoError(path, lines.number(),
                          record() + ", " + what() + ": '" + std::string(tokens[t].substr(0, 40)) +
                              "' is not a " + type_name(type) + (type.kind == 'F' ? "" : " in its range"));
          }
          ++t;
          return v;
        };
        if (!p.list) {
          values.push_back(take(p.type, 0));
          continue;
        }
        const double n = take(p.count_type, 1);
        if (n < 0)
          throw IoError(path, lines.number(), record() + ": list '" + p.name + "' has a negative length");
        for (double k = 0; k < n; ++k) take(p.type, 2);
        values.push_back(n);
      }
      if (t != tokens.size()) {
        throw IoError(path, lines.number(),
                      record() + ": " + std::to_string(tokens.size()) + " values where the header declares " +
                          std::to_string(t) + " (one record per line)");
      }
      if (!points) continue;
      const Eigen::Vector3d p(values[static_cast<std::size_t>(columns.axis[0])],
                              values[static_cast<std::size_t>(columns.axis[1])],
                              values[static_cast<std::size_t>(columns.axis[2])]);
      if (!p.allFinite()) {
        ++cloud.dropped_nonfinite;
        continue;
      }
      cloud.points.push_back(p);
      if (columns.intensity >= 0)
        cloud.intensity.push_back(static_cast<float>(values[static_cast<std::size_t>(columns.intensity)]));
    }
    if (!points) continue;
    if (!header.ply && lines.next(tokens)) {  // a PCD: nothing follows its points
      throw IoError(path, lines.number(),
                    "a data line after the " + std::to_string(e.count) +
                        " points the header declares (POINTS, line " + std::to_string(e.line) + ")");
    }
    return cloud;
  }
  return cloud;
}

}  // namespace topomap::io::detail
