#pragma once
/// \file
/// The one number parser of topomap's text formats (KITTI poses/calib/times, .xyz, TUM, g2o), so that
/// every reader accepts and refuses the same spellings.

#include <optional>
#include <string_view>

namespace topomap::io {

/// Parses a whole token as a double, independent of the locale: decimal or scientific notation, an
/// optional leading '+' or '-'. Returns nothing when any character is left over or the value is beyond
/// double's range ("1e400"). "nan" and "inf" parse: the caller decides whether to accept them.
std::optional<double> parse_number(std::string_view token);

}  // namespace topomap::io
