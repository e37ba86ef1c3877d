#pragma once
/// \file
/// The parts of the Python module topomap._topomap, one per concept (python/*.cpp), and the conversions
/// they share between NumPy arrays and Eigen.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace topomap::python {

namespace py = pybind11;

/// topomap.IoError (a subclass of OSError) and the translation of C++ exceptions into Python ones.
void register_errors(py::module_& m);
/// topomap.polytope() and topomap.Polytope.
void bind_polytope(py::module_& m);
/// topomap.Map, topomap.MapPolytope and topomap.Path.
void bind_map(py::module_& m);
/// topomap.build(): the pipeline of `topomap build` (mapping::build_sequence).
void bind_build(py::module_& m);

/// The points of an (N, 3) float64 array (any strides), copied once into the vector generate() takes.
/// Throws std::invalid_argument naming `name` for another dtype, shape or a non-array.
std::vector<Eigen::Vector3d> points_from_array(const py::handle& array, const std::string& name);
/// Three finite numbers (a sequence or an array of 3); std::invalid_argument naming `name` otherwise.
Eigen::Vector3d finite_point(const py::handle& value, const std::string& name);

/// Read-only NumPy views of Eigen storage (no copy); `owner` keeps the storage alive.
py::array matrix_view(const Eigen::MatrixX3d& m, const py::handle& owner);
py::array vector_view(const Eigen::VectorXd& v, const py::handle& owner);
py::array point_view(const Eigen::Vector3d& p, const py::handle& owner);
py::array points_view(const std::vector<Eigen::Vector3d>& points, const py::handle& owner);

}  // namespace topomap::python
