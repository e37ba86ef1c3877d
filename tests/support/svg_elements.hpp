#pragma once
/// \file
/// An SVG picture read back as XML (Boost.PropertyTree's XML parser: a malformed document throws), as a
/// flat list of elements with their attributes, text, and the `data-poses` of the enclosing
/// <g class="panel">, so that a test can count what a picture shows.

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace topomap::testing {

struct SvgElement {
  std::string tag;
  std::map<std::string, std::string> attributes;
  std::string text;   ///< the element's own text (a <text> element's label)
  std::string panel;  ///< data-poses of the enclosing panel group; empty outside panels
  std::string attribute(const std::string& name) const {
    const auto it = attributes.find(name);
    return it == attributes.end() ? std::string() : it->second;
  }
};

namespace detail {
inline void collect(const boost::property_tree::ptree& tree, const std::string& panel,
                    std::vector<SvgElement>& out) {
  for (const auto& [tag, child] : tree) {
    if (tag == "<xmlattr>" || tag == "<xmlcomment>") continue;
    SvgElement e;
    e.tag = tag;
    e.text = child.data();
    if (const auto attributes = child.get_child_optional("<xmlattr>"))
      for (const auto& [name, value] : *attributes) e.attributes[name] = value.data();
    e.panel = e.tag == "g" && e.attribute("class") == "panel" ? e.attribute("data-poses") : panel;
    out.push_back(e);
    collect(child, e.panel, out);
  }
}
}  // namespace detail

/// Every element of `svg` in document order. Throws boost::property_tree::xml_parser_error when `svg` is
/// not well-formed XML.
inline std::vector<SvgElement> svg_elements(const std::string& svg) {
  std::istringstream in(svg);
  boost::property_tree::ptree tree;
  boost::property_tree::read_xml(in, tree);
  std::vector<SvgElement> out;
  detail::collect(tree, "", out);
  return out;
}

/// The elements of class `name` (inside panel `panel` when it is not "*").
inline std::vector<SvgElement> of_class(const std::vector<SvgElement>& elements, const std::string& name,
                                        const std::string& panel = "*") {
  std::vector<SvgElement> out;
  for (const SvgElement& e : elements)
    if (e.attribute("class") == name && (panel == "*" || e.panel == panel)) out.push_back(e);
  return out;
}

/// The number of "x,y" pairs in a points attribute.
inline std::size_t point_count(const std::string& points) {
  std::istringstream in(points);
  std::string pair;
  std::size_t n = 0;
  while (in >> pair) ++n;
  return n;
}

}  // namespace topomap::testing
