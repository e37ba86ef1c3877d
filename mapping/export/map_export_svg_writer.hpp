#pragma once
/// \file
/// Small pieces of SVG text shared by the pictures of `topomap export` (top view, trajectory error
/// plot): numbers with a fixed number of decimals (pixels), escaped text, point lists. Internal.

#include <Eigen/Core>
#include <cstdio>
#include <string>
#include <vector>

namespace topomap::mapping::svg {

/// `v` with one decimal (a tenth of a pixel: below what a screen shows, and short).
inline std::string px(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

/// `v` with `decimals` decimals, for labels.
inline std::string fixed(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

/// `text` with & < > " as XML character references (file names go into titles).
inline std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// "x1,y1 x2,y2 ..." of pixel positions.
inline std::string points(const std::vector<Eigen::Vector2d>& pixels) {
  std::string text;
  for (const Eigen::Vector2d& p : pixels) text += (text.empty() ? "" : " ") + px(p.x()) + "," + px(p.y());
  return text;
}

/// The XML declaration and the <svg> element of a `width` x `height` pixel picture on white.
inline std::string open(int width, int height) {
  const std::string w = std::to_string(width), h = std::to_string(height);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"sans-serif\">\n" +
         "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

/// A <text> element at (x, y) pixels; `attributes` are added as given (e.g. class, font-size).
inline std::string text(double x, double y, const std::string& content, const std::string& attributes) {
  return "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" " + attributes + ">" + escaped(content) + "</text>\n";
}

}  // namespace topomap::mapping::svg
