// The compiled part of the Python package topomap (python/topomap/__init__.py re-exports it).
#include "python/bindings.hpp"

PYBIND11_MODULE(_topomap, m) {
  m.doc() = "topomap: convex free-space polytopes and topological maps (see docs/api.md)";
  m.attr("__version__") = TOPOMAP_VERSION;
  topomap::python::register_errors(m);
  topomap::python::bind_polytope(m);
  topomap::python::bind_map(m);
  topomap::python::bind_build(m);
}
