#include "io/text_parsing.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/number.hpp"

namespace topomap::io::detail {

std::ifstream open_for_reading(const std::string& path, bool binary) {
  require_regular_file(path);
  std::ifstream in(path, binary ? std::ios::binary : std::ios::in);
  if (!in) throw IoError(path, "cannot open for reading (missing or unreadable)");
  return in;
}

void for_each_content_line(const std::string& path,
                           const std::function<void(std::size_t, std::string_view)>& on_line) {
  std::ifstream in = open_for_reading(path);
  std::string text;
  std::size_t line = 1;
  for (; std::getline(in, text); ++line) {
    if (!is_blank_or_comment(text)) on_line(line, text);
  }
  // getline stops on an error as on the end: only badbit tells them apart (an I/O error mid-file).
  if (in.bad()) throw IoError(path, line, "read failed (an I/O error); the lines before it were read");
}

void for_each_number_line(const std::string& path,
                          const std::function<void(std::size_t, const std::vector<double>&)>& on_line) {
  std::vector<double> numbers;
  for_each_content_line(path, [&](std::size_t line, std::string_view text) {
    parse_numbers_or_throw(path, line, text, numbers);
    on_line(line, numbers);
  });
}

namespace {
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',';
}
}  // namespace

long parse_numbers(std::string_view line, std::vector<double>& numbers) {
  numbers.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t end = i;
    while (end < line.size() && !is_space(line[end])) ++end;
    const std::optional<double> value = parse_number(line.substr(i, end - i));
    if (!value) return static_cast<long>(numbers.size());
    numbers.push_back(*value);
    i = end;
  }
  return -1;
}

void parse_numbers_or_throw(const std::string& path, std::size_t line, std::string_view text,
                            std::vector<double>& numbers) {
  const long bad = parse_numbers(text, numbers);
  if (bad < 0) return;
  std::size_t i = 0;
  for (long token = 0; token <= bad; ++token) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (token == bad) break;
    while (i < text.size() && !is_space(text[i])) ++i;
  }
  std::size_t end = i;
  while (end < text.size() && !is_space(text[end])) ++end;
  throw IoError(path, line,
                "token " + std::to_string(bad + 1) + " is not a number: '" +
                    std::string(text.substr(i, std::min<std::size_t>(end - i, 40))) + "'");
}

bool is_blank_or_comment(std::string_view line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!is_space(c)) return false;
  }
  return true;
}

void require_finite_count(const std::string& path, std::size_t line, const std::vector<double>& numbers,
                          std::size_t expected, std::string_view what) {
  if (numbers.size() != expected) {
    throw IoError(path, line,
                  std::string(what) + ": expected " + std::to_string(expected) + " numbers, found " +
                      std::to_string(numbers.size()));
  }
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    if (!std::isfinite(numbers[k])) {
      throw IoError(path, line, std::string(what) + ": value " + std::to_string(k + 1) + " is not finite");
    }
  }
}

void require_plausible_translation(const std::string& path, std::size_t line, const Eigen::Vector3d& t) {
  const double distance = t.stableNorm();  // no overflow to inf for 1e308
  if (distance <= kMaxTranslationMetres) return;
  char value[32];
  std::snprintf(value, sizeof value, "%.6g", distance);
  throw IoError(path, line,
                "translation of " + std::string(value) + " m: expected at most " +
                    std::to_string(static_cast<long>(kMaxTranslationMetres)) +
                    " m (10,000 km; a drive is a few km)");
}

}  // namespace topomap::io::detail
