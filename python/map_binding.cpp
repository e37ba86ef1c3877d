// topomap.Map: a map file written by `topomap build`, loaded and validated once, with the queries of
// `topomap query` (info, contains, path, connected) and its polytopes' halfspaces as NumPy views.
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "io/atomic_file.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/query/map_query.hpp"
#include "mapping/query/map_query_report.hpp"
#include "python/bindings.hpp"

namespace topomap::python {

namespace {

namespace mp = topomap::mapping;

/// The map and its index; the index refers to the map, so the pair never moves (held by shared_ptr).
struct MapState {
  MapState(std::string file, mp::TopoMap loaded)
      : path(std::move(file)), map(std::move(loaded)), index(map) {}
  MapState(const MapState&) = delete;
  MapState& operator=(const MapState&) = delete;
  std::string path;
  mp::TopoMap map;
  mp::MapIndex index;

  const mp::MapPolytope& polytope(std::int64_t id) const {
    if (!index.known(id)) {
      const std::size_t n = map.polytopes.size();
      // The same words as `topomap query MAP connected I J` for an unknown id.
      throw std::out_of_range("polytope " + std::to_string(id) + " is not in the map (it has " +
                              std::to_string(n) + " polytopes" +
                              (n > 0 ? ", ids 0.." + std::to_string(n - 1) : std::string()) + ")");
    }
    return map.polytopes[static_cast<std::size_t>(id)];
  }
};
using State = std::shared_ptr<const MapState>;

/// One polytope of a map (world frame); keeps the map alive.
struct PolytopeRef {
  State state;
  const mp::MapPolytope* p;
};

/// A free-space path; keeps the map alive for the halfspace views.
struct PathResult {
  State state;
  mp::FreePath path;
};

State load(const py::handle& file) {
  // str or bytes or any os.PathLike; another type is os.fspath's TypeError.
  const auto path = py::module_::import("os").attr("fspath")(file).cast<std::string>();
  py::gil_scoped_release unlocked;
  io::require_regular_file(path, "map");
  return std::make_shared<const MapState>(path, mp::load_map(path));
}

py::list halfspaces(const py::object& self) {
  const PathResult& r = self.cast<const PathResult&>();
  py::list out;
  for (mp::PolytopeId id : r.path.polytopes) {
    const mp::MapPolytope& p = r.state->map.polytopes[id];
    out.append(py::make_tuple(matrix_view(p.A_world, self), vector_view(p.b_world, self)));
  }
  return out;
}

void bind_results(py::module_& m) {
  py::class_<PolytopeRef>(m, "MapPolytope", "A polytope of a map, world frame (metres); read-only views.")
      .def_property_readonly("id", [](const PolytopeRef& r) { return r.p->id; })
      .def_property_readonly(
          "keyframe", [](const PolytopeRef& r) { return r.p->anchor; }, "the keyframe it was generated in")
      .def_property_readonly(
          "A", [](py::object s) { return matrix_view(s.cast<const PolytopeRef&>().p->A_world, s); },
          "(planes, 3) unit outward normals: A x <= b inside")
      .def_property_readonly(
          "b", [](py::object s) { return vector_view(s.cast<const PolytopeRef&>().p->b_world, s); })
      .def_property_readonly(
          "vertices",
          [](py::object s) { return points_view(s.cast<const PolytopeRef&>().p->vertices_world, s); })
      .def_property_readonly(
          "interior_point",
          [](py::object s) { return point_view(s.cast<const PolytopeRef&>().p->interior_world, s); })
      .def_property_readonly("interior_depth", [](const PolytopeRef& r) { return r.p->interior_depth; })
      .def_property_readonly(
          "volume", [](const PolytopeRef& r) { return r.p->volume_m3; }, "m^3")
      .def(
          "contains",
          [](const PolytopeRef& r, const py::handle& x, double tolerance) {
            return r.p->contains(finite_point(x, "x"), tolerance);
          },
          py::arg("x"), py::arg("tolerance") = 0.0)
      .def("__repr__", [](const PolytopeRef& r) {
        return "<topomap.MapPolytope " + std::to_string(r.p->id) + ": " +
               std::to_string(r.p->b_world.size()) + " planes>";
      });

  py::class_<PathResult>(m, "Path",
                         "A polyline through free space: segment k (waypoints[k] -> waypoints[k+1]) lies in "
                         "polytope polytopes[k]; truthy when found.")
      .def_property_readonly("found", [](const PathResult& r) { return r.path.found; })
      .def_property_readonly(
          "reason", [](const PathResult& r) { return r.path.reason; }, "why not found")
      .def_property_readonly(
          "waypoints",
          [](py::object s) { return points_view(s.cast<const PathResult&>().path.waypoints, s); })
      .def_property_readonly("polytopes", [](const PathResult& r) { return py::cast(r.path.polytopes); })
      .def_property_readonly("length_m", [](const PathResult& r) { return r.path.length_m; })
      .def_property_readonly("halfspaces", &halfspaces, "per segment's polytope: (A, b), world frame")
      .def("__bool__", [](const PathResult& r) { return r.path.found; })
      .def("__repr__", [](const PathResult& r) {
        return r.path.found ? "<topomap.Path: " + std::to_string(r.path.polytopes.size()) + " segments, " +
                                  std::to_string(r.path.length_m) + " m>"
                            : "<topomap.Path: not found: " + r.path.reason + ">";
      });
}

}  // namespace

void bind_map(py::module_& m) {
  bind_results(m);
  py::class_<MapState, std::shared_ptr<MapState>>(m, "Map", "A map file written by `topomap build`.")
      .def_static(
          "load", [](const py::handle& file) { return std::const_pointer_cast<MapState>(load(file)); },
          py::arg("path"), "Reads and validates a map file; topomap.IoError (an OSError) names the problem.")
      .def_readonly("file", &MapState::path, "the map file it was loaded from")
      .def("__len__", [](const MapState& s) { return s.map.polytopes.size(); })
      .def_property_readonly("components", [](const MapState& s) { return s.index.components(); })
      .def(
          "info",
          [](const MapState& s) {
            return py::module_::import("json").attr("loads")(mp::report_info(s.index, true));
          },
          "the fields of `topomap query MAP info --json` as a dict")
      .def(
          "contains",
          [](const MapState& s, const py::handle& x) { return s.index.containing(finite_point(x, "x")); },
          py::arg("x"), "ids of the polytopes containing x (world frame, m), ascending")
      .def(
          "path",
          [](const std::shared_ptr<MapState>& s, const py::handle& a, const py::handle& b) {
            const Eigen::Vector3d from = finite_point(a, "a"), to = finite_point(b, "b");
            py::gil_scoped_release unlocked;
            return PathResult{s, s->index.path(from, to)};
          },
          py::arg("a"), py::arg("b"), "the shortest free-space path from a to b (world frame, m)")
      .def(
          "connected",
          [](const std::shared_ptr<MapState>& s, std::int64_t i, std::int64_t j) {
            s->polytope(i);
            s->polytope(j);
            py::gil_scoped_release unlocked;
            return PathResult{
                s, s->index.path_between(static_cast<mp::PolytopeId>(i), static_cast<mp::PolytopeId>(j))};
          },
          py::arg("i"), py::arg("j"), "the shortest path between two polytopes' interior points")
      .def(
          "polytope",
          [](const std::shared_ptr<MapState>& s, std::int64_t id) {
            return PolytopeRef{s, &s->polytope(id)};
          },
          py::arg("id"), "polytope `id`; IndexError when the map has no such polytope")
      .def("__repr__", [](const MapState& s) {
        return "<topomap.Map " + s.path + ": " + std::to_string(s.map.keyframes.size()) + " keyframes, " +
               std::to_string(s.map.polytopes.size()) + " polytopes>";
      });
}

}  // namespace topomap::python
