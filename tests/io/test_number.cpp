// io::parse_number: the one number parser of the text formats (KITTI, .xyz, TUM, g2o).
#include "io/number.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "posegraph/g2o_error.hpp"
#include "posegraph/g2o_reader.hpp"

namespace topomap::io {
namespace {

TEST(ParseNumber, AcceptsDecimalScientificAndOneSign) {
  EXPECT_EQ(parse_number("1.5"), 1.5);
  EXPECT_EQ(parse_number("+1.5"), 1.5);
  EXPECT_EQ(parse_number("-1.5e-3"), -1.5e-3);
  EXPECT_EQ(parse_number("2E2"), 200.0);
  EXPECT_TRUE(std::isnan(*parse_number("nan")));
  EXPECT_TRUE(std::isinf(*parse_number("-inf")));
}

TEST(ParseNumber, RefusesLeftoversDoubleSignsAndOverflow) {
  for (const char* bad : {"", "+", "-", "++1", "+-1", "--1", "1.5x", "1,5", " 1", "1e400", "0x10"})
    EXPECT_FALSE(parse_number(bad).has_value()) << "'" << bad << "'";
}

// Both readers use it: a leading '+' reads in a g2o file as it does in a KITTI poses file.
TEST(ParseNumber, TheG2oReaderTakesTheSameSpellings) {
  std::istringstream graph("VERTEX_SE2 0 +0 0 0\nVERTEX_SE2 1 +1.0 -0 +0\nEDGE_SE2 0 1 +1 0 0 1 0 0 1 0 1\n");
  const posegraph::PoseGraph g = posegraph::parse_g2o(graph, "plus.g2o");
  EXPECT_EQ(g.nodes().size(), 2u);
  std::istringstream bad("VERTEX_SE2 0 ++0 0 0\n");
  EXPECT_THROW(posegraph::parse_g2o(bad, "bad.g2o"), posegraph::G2oError);
  std::istringstream bad_again("VERTEX_SE2 0 ++0 0 0\n");
  EXPECT_THROW(posegraph::parse_g2o(bad_again, "bad.g2o"), IoError) << "a G2oError is an io::IoError";
}

}  // namespace
}  // namespace topomap::io
