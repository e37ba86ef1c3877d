#pragma once
/// \file
/// PNG pictures of `topomap export`: the SVG rendered by rsvg-convert (Debian package librsvg2-bin).

#include <string>

namespace topomap::mapping {

/// The PNG bytes of `svg`: rsvg-convert started without a shell, the SVG on its stdin and the PNG read
/// from its stdout, so that no file is written here (the caller writes the PNG atomically) and no SVG is
/// left beside it. The PNG has the SVG's width and height in pixels. Throws std::runtime_error starting
/// with `output` (the option and file, "--png top.png") and naming `picture` when rsvg-convert cannot be
/// started, fails, is killed, or writes something that is not a PNG.
std::string png_of_svg(const std::string& svg, const std::string& output, const std::string& picture);

}  // namespace topomap::mapping
