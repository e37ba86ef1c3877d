#pragma once
/// \file
/// Validators for numeric command-line options. CLI11's own Range lets NaN through (every comparison
/// with NaN is false) and says nothing of units, so every numeric option of topomap is checked here:
/// the value must parse completely, be finite and lie in a documented closed range.

#include <CLI/CLI.hpp>

#include <cmath>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>

namespace topomap::tools {

/// Accepts a finite number in [lo, hi]; `unit` ("m", "s", ...) is named in the message and the help.
/// NaN, Inf and numbers outside the range are refused before the command runs, with the range stated
/// in plain digits (never a 309-digit bound).
inline CLI::Validator finite_in(double lo, double hi, const std::string& unit = "") {
  std::ostringstream range;
  range.imbue(std::locale::classic());
  range << "[" << lo << ", " << hi << "]" << (unit.empty() ? "" : " " + unit);
  const std::string described = range.str();
  auto check = [lo, hi, described](std::string& text) -> std::string {
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double value = 0.0;
    std::string rest;
    // operator>> reads neither "nan" nor "inf", so both are refused here as not numbers.
    if (!(in >> value) || (in >> rest))
      return "'" + text + "' is not a finite number; expected one in " + described;
    if (!std::isfinite(value) || value < lo || value > hi) return "'" + text + "' is outside " + described;
    return "";
  };
  return CLI::Validator(check, "in " + described);
}

/// `parse()` (a name-to-enum parser such as polytope::mode_from_string), with the option's name put
/// before a refusal: "--mode must be paper or large; found 'x'".
template <typename Parse>
auto parse_named(const char* option, Parse parse) {
  try {
    return parse();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(option) + " " + e.what());
  }
}

}  // namespace topomap::tools
