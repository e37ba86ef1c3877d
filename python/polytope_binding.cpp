// topomap.polytope(points, query, box=None, margin=0.0, mode="paper", star_cells=0, relax=True,
//                  turn=True, split=True):
// polytope::generate on a NumPy array. The points are copied once (into the std::vector generate() takes);
// the result's arrays are read-only views of the C++ result, which the returned topomap.Polytope owns.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "polytope/polytope.hpp"
#include "python/bindings.hpp"

namespace topomap::python {

namespace {

namespace poly = topomap::polytope;

poly::Box box_from(const py::handle& value) {
  poly::Box box;
  if (value.is_none()) return box;
  const py::array_t<double> a = py::array_t<double, py::array::forcecast>::ensure(value);
  if (!a || a.size() != 6) {
    throw std::invalid_argument(
        "box must be six numbers xmin, ymin, zmin, xmax, ymax, zmax (metres) or [[xmin, ymin, zmin], [xmax, "
        "ymax, zmax]], not " +
        std::string(py::repr(value)));
  }
  const double* v = a.data();
  for (int k = 0; k < 6; ++k) {
    if (!std::isfinite(v[k]))
      throw std::invalid_argument("box must be finite, not " + std::string(py::repr(value)));
  }
  box.min = Eigen::Vector3d(v[0], v[1], v[2]);
  box.max = Eigen::Vector3d(v[3], v[4], v[5]);
  if (!(box.min.array() < box.max.array()).all()) {
    throw std::invalid_argument("box must have min < max on every axis, not " + std::string(py::repr(value)));
  }
  return box;
}

poly::Options options_from(const py::handle& box, double margin, const std::string& mode, int star_cells,
                           bool relax, bool turn, bool split) {
  poly::Options options;
  options.box = box_from(box);
  if (!std::isfinite(margin) || margin < 0.0) {
    throw std::invalid_argument("margin must be a finite distance >= 0 (metres), not " +
                                std::to_string(margin));
  }
  options.margin = margin;
  if (mode != "paper" && mode != "large") {
    throw std::invalid_argument("mode must be 'paper' or 'large', not '" + mode + "'");
  }
  options.mode = mode == "large" ? poly::Mode::large : poly::Mode::paper;
  options.star_cells = star_cells;  // its range is generate()'s own check (polytope::validate_options)
  options.relax = relax;
  options.turn = turn;
  options.split = split;
  return options;
}

py::list faces_of(const poly::Polytope& p) {
  py::list faces;
  for (const std::vector<int>& f : p.faces)
    faces.append(py::array_t<int>(static_cast<py::ssize_t>(f.size()), f.data()));
  return faces;
}

py::dict counts_of(const poly::Counts& c) {
  py::dict d;
  d["input_points"] = c.input_points;
  d["dropped_nonfinite"] = c.dropped_nonfinite;
  d["outside_box"] = c.outside_box;
  d["flipped_points"] = c.flipped_points;
  d["star_vertices"] = c.star_vertices;
  d["star_cells"] = c.star_cells;
  d["repaired_violations"] = c.repaired_violations;
  d["repair_planes"] = c.repair_planes;
  d["relaxed_planes"] = c.relaxed_planes;
  d["turned_planes"] = c.turned_planes;
  d["split_planes"] = c.split_planes;
  d["relax_rounds"] = c.relax_rounds;
  d["qhull_hulls"] = c.qhull_hulls;
  return d;
}

py::dict timings_of(const poly::Timings& t) {
  py::dict d;
  d["crop"] = t.crop_ms;
  d["flip"] = t.flip_ms;
  d["hull"] = t.hull_ms;
  d["convexify"] = t.convexify_ms;
  d["reduce_verify_repair"] = t.reduce_verify_repair_ms;
  d["finish"] = t.finish_ms;
  d["relax"] = t.relax_ms;
  d["enlarge"] = t.enlarge_ms;
  d["total"] = t.total_ms;
  return d;
}

std::string describe(const poly::Polytope& p) {
  char text[160];
  std::snprintf(text, sizeof text, "<topomap.Polytope: %zu planes, %zu vertices, %.3f m^3>", p.plane_count(),
                p.vertices.size(), p.volume());
  return text;
}

}  // namespace

void bind_polytope(py::module_& m) {
  using P = poly::Polytope;
  py::class_<P>(m, "Polytope",
                "A convex point-free polytope {x : A x <= b} in the frame of the input points (metres); "
                "the arrays are read-only views of it.")
      .def_property_readonly(
          "A", [](py::object self) { return matrix_view(self.cast<const P&>().A, self); },
          "(planes, 3) unit outward normals")
      .def_property_readonly(
          "b", [](py::object self) { return vector_view(self.cast<const P&>().b, self); },
          "(planes,) offsets: b - A x is the distance of x to each plane (m)")
      .def_property_readonly(
          "vertices", [](py::object self) { return points_view(self.cast<const P&>().vertices, self); },
          "(V, 3) vertices")
      .def_property_readonly(
          "faces", [](const P& p) { return faces_of(p); },
          "per plane: its vertex indices, counter-clockwise seen from outside")
      .def_property_readonly("volume", &P::volume, "m^3")
      .def_property_readonly(
          "interior_point",
          [](py::object self) { return point_view(self.cast<const P&>().interior_point, self); },
          "Chebyshev centre (3,)")
      .def_readonly("interior_depth", &P::interior_depth, "radius of the largest ball at interior_point (m)")
      .def_property_readonly("query",
                             [](py::object self) { return point_view(self.cast<const P&>().query, self); })
      .def_readonly("query_depth", &P::query_depth, "distance from the query to the nearest plane (m)")
      .def_readonly("radius", &P::radius, "sphere-flip radius used (m)")
      .def_property_readonly("planes", &P::plane_count, "number of planes (rows of A)")
      .def_property_readonly("counts", [](const P& p) { return counts_of(p.counts); })
      .def_property_readonly("timings_ms", [](const P& p) { return timings_of(p.timings); })
      .def(
          "contains",
          [](const P& p, const py::handle& x, double tolerance) {
            return p.contains(finite_point(x, "x"), tolerance);
          },
          py::arg("x"), py::arg("tolerance") = 0.0, "a.x <= b + tolerance for every plane")
      .def("__repr__", &describe);

  m.def(
      "polytope",
      [](const py::handle& points, const py::handle& query, const py::handle& box, double margin,
         const std::string& mode, int star_cells, bool relax, bool turn, bool split) {
        const poly::Options options = options_from(box, margin, mode, star_cells, relax, turn, split);
        const Eigen::Vector3d q = finite_point(query, "query");
        const std::vector<Eigen::Vector3d> cloud = points_from_array(points, "points");
        py::gil_scoped_release unlocked;  // generate() touches no Python object
        return poly::generate(cloud, q, options);
      },
      py::arg("points"), py::arg("query"), py::arg("box") = py::none(), py::arg("margin") = 0.0,
      py::arg("mode") = "paper", py::arg("star_cells") = 0, py::arg("relax") = true, py::arg("turn") = true,
      py::arg("split") = true,
      "The largest convex polytope around `query` free of `points` ((N, 3) float64, metres; rows with NaN "
      "or Inf are ignored). box: xmin, ymin, zmin, xmax, ymax, zmax (default +-10 m); margin: every plane "
      "at least this far from the query (m); mode: 'paper' or 'large'; star_cells: the star polytope "
      "from the nearest point per direction cell, this many cells per cube face edge (faster on lidar "
      "scans, every point still verified; 0: by mode, paper 32 from 4,096 points in the box when the "
      "cells keep at most half of them, large 32 above 32,768; counts['star_cells'] says); relax: the "
      "planes moved back out to the nearest point no other plane keeps out (the default; larger; "
      "counts['relaxed_planes']; False: the paper's planes as they are); turn: with relax, each plane "
      "also turned to face the points it alone keeps out when that grows the polytope (the default; "
      "counts['turned_planes']); split: with relax, each plane also replaced by planes tangent to the "
      "polytope's inertia ellipsoid when that grows it (the default; counts['split_planes']). Raises "
      "ValueError for bad input (also a "
      "query outside the box or too close to a point).");
}

}  // namespace topomap::python
