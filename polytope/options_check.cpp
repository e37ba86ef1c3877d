// validate_options: every numeric option of generate() in its documented range (polytope.hpp, limits),
// checked in one place so the command line, the map builder's configuration and every other caller get
// the same refusal before anything is computed; and the names of the mode and hull choices.
#include <cmath>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>

#include "polytope/polytope.hpp"

namespace topomap::polytope {

namespace {

/// "polytope: NAME = VALUE is not a finite number / is outside RANGE UNIT (WHAT)".
[[noreturn]] void refuse(const std::string& name, double value, const std::string& range,
                         const std::string& unit, const std::string& what) {
  std::ostringstream msg;
  msg.imbue(std::locale::classic());
  msg << "polytope: " << name << " = " << value
      << (std::isfinite(value) ? " is outside its valid range " : " is not a finite number; valid range ")
      << range << (unit.empty() ? "" : " " + unit) << " (" << what << ")";
  throw std::invalid_argument(msg.str());
}

std::string closed(double lo, double hi) {
  std::ostringstream range;
  range.imbue(std::locale::classic());
  range << "[" << lo << ", " << hi << "]";
  return range.str();
}

/// value in [lo, hi]; NaN fails the comparison and is refused as not a number.
void require_in(const std::string& name, double value, double lo, double hi, const std::string& unit,
                const std::string& what) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) refuse(name, value, closed(lo, hi), unit, what);
}

}  // namespace

void validate_options(const Options& o) {
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    require_in(std::string("box.min.") + axes[k], o.box.min[k], -limits::max_coordinate_m,
               limits::max_coordinate_m, "m", "bounding box, input frame");
    require_in(std::string("box.max.") + axes[k], o.box.max[k], -limits::max_coordinate_m,
               limits::max_coordinate_m, "m", "bounding box, input frame");
    if (!(o.box.min[k] < o.box.max[k])) {
      std::ostringstream msg;
      msg.imbue(std::locale::classic());
      msg << "polytope: empty box: box.min." << axes[k] << " = " << o.box.min[k] << " m is not below box.max."
          << axes[k] << " = " << o.box.max[k] << " m";
      throw std::invalid_argument(msg.str());
    }
  }
  require_in("radius", o.radius, 0.0, limits::max_radius_m, "m", "sphere-flip radius; 0: radius_factor");
  if (o.radius == 0.0 && !(std::isfinite(o.radius_factor) && o.radius_factor > 0.5 &&
                           o.radius_factor <= limits::max_radius_factor)) {
    std::ostringstream range;
    range.imbue(std::locale::classic());
    range << "(0.5, " << limits::max_radius_factor << "]";
    refuse("radius_factor", o.radius_factor, range.str(), "",
           "flip radius over the largest distance in the box");
  }
  require_in("margin", o.margin, 0.0, limits::max_margin_m, "m",
             "least distance of every plane from the query");
  require_in("min_clearance", o.min_clearance, limits::min_clearance_m, limits::max_clearance_m, "m",
             "least distance of every point from the query");
  require_in("hull_tolerance", o.hull_tolerance, limits::min_tolerance_m, limits::max_tolerance_m, "m",
             "distance under which a point is on a hull facet");
  require_in("verify_tolerance", o.verify_tolerance, 0.0, limits::max_tolerance_m, "m",
             "distance under which a point on a plane is not inside");
  require_in("box_face_samples", o.box_face_samples, 0, limits::max_box_face_samples, "",
             "virtual points per box edge between the corners");
  require_in("star_cells", o.star_cells, 0, limits::max_star_cells, "",
             "direction cells per cube face for the star polytope (0: every point)");
  require_in("large_iterations", o.large_iterations, 0, limits::max_large_iterations, "",
             "large mode's enlargement rounds");
  if (o.mode != Mode::paper && o.mode != Mode::large)
    throw std::invalid_argument("polytope: mode is neither paper nor large");
  if (o.hull != HullBackend::quickhull && o.hull != HullBackend::qhull)
    throw std::invalid_argument("polytope: hull is neither quickhull nor qhull");
}

std::string to_string(Mode mode) {
  return mode == Mode::large ? "large" : "paper";
}

std::string to_string(HullBackend hull) {
  return hull == HullBackend::qhull ? "qhull" : "quickhull";
}

Mode mode_from_string(const std::string& name) {
  for (const Mode m : {Mode::paper, Mode::large})
    if (to_string(m) == name) return m;
  throw std::invalid_argument("must be paper or large; found '" + name + "'");
}

HullBackend hull_from_string(const std::string& name) {
  for (const HullBackend h : {HullBackend::quickhull, HullBackend::qhull})
    if (to_string(h) == name) return h;
  throw std::invalid_argument("must be quickhull or qhull; found '" + name + "'");
}

}  // namespace topomap::polytope
