// tools/option_checks.hpp: numeric options are finite and in range, or refused before a command runs.
#include "tools/option_checks.hpp"

#include <gtest/gtest.h>

namespace topomap::tools {
namespace {

/// Parses `--x VALUE` against a validator in [lo, hi]; returns the parse error, or "" when accepted.
std::string parse_error(const std::string& value, double lo = 0.0, double hi = 10.0) {
  CLI::App app;
  double x = 0.0;
  app.add_option("--x", x)->check(finite_in(lo, hi, "m"));
  try {
    app.parse(std::vector<std::string>{value, "--x"});  // CLI11 takes the arguments in reverse order
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(FiniteIn, AcceptsNumbersInTheClosedRange) {
  EXPECT_EQ(parse_error("0"), "");
  EXPECT_EQ(parse_error("10"), "");
  EXPECT_EQ(parse_error("2.5e0"), "");
}

TEST(FiniteIn, RefusesNanInfAndOutOfRangeWithTheRangeInPlainDigits) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "1e400", "10.0001", "-1", "1e200", "3m", ""}) {
    const std::string error = parse_error(bad);
    EXPECT_NE(error, "") << bad;
    EXPECT_NE(error.find("[0, 10] m"), std::string::npos) << bad << ": " << error;
  }
  const std::string huge = parse_error("1e300", 1.0, 1e6);
  EXPECT_NE(huge.find("[1, 1e+06]"), std::string::npos) << huge;
  EXPECT_LT(huge.size(), 200u) << "no 309-digit bound: " << huge;
}

}  // namespace
}  // namespace topomap::tools
