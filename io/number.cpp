#include "io/number.hpp"

#include <charconv>
#include <system_error>

namespace topomap::io {

std::optional<double> parse_number(std::string_view token) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;  // from_chars takes '-' but not '+'
  if (first == last || *first == '+' || (*first == '-' && first != token.data())) return std::nullopt;
  double value = 0.0;
  const auto [end, status] = std::from_chars(first, last, value);
  if (status != std::errc() || end != last) return std::nullopt;
  return value;
}

}  // namespace topomap::io
