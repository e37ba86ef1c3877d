// Conversions between NumPy arrays and Eigen for the bindings. Input is checked here, so that a wrong
// dtype or shape is a ValueError with the expected and the found value, never a crash or a silent cast.
#include <cmath>
#include <stdexcept>

#include "python/bindings.hpp"

namespace topomap::python {

namespace {

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) text += (k ? ", " : "") + std::to_string(a.shape(k));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

/// A read-only array over `data` with `shape` and byte `strides`, kept alive by `owner`.
py::array view(std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, const double* data,
               const py::handle& owner) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
  // The storage belongs to the C++ result: writing into it would silently break its invariants.
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

}  // namespace

std::vector<Eigen::Vector3d> points_from_array(const py::handle& object, const std::string& name) {
  if (!py::isinstance<py::array>(object)) {
    throw std::invalid_argument(name + " must be a NumPy array of shape (N, 3) and dtype float64, not a " +
                                std::string(py::str(py::type::of(object).attr("__name__"))) +
                                " (use numpy.asarray(..., dtype=numpy.float64))");
  }
  const py::array a = py::reinterpret_borrow<py::array>(object);
  if (!a.dtype().is(py::dtype::of<double>())) {
    throw std::invalid_argument(name + " must have dtype float64, not " + std::string(py::str(a.dtype())) +
                                " (convert it once with .astype(numpy.float64))");
  }
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw std::invalid_argument(name + " must have shape (N, 3) (x, y, z in metres per row), not " +
                                shape_text(a));
  }
  // unchecked<> reads through the strides: a C-contiguous array or any slice of one is copied once, here.
  const auto r = a.unchecked<double, 2>();
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
    points[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1), r(i, 2)};
  return points;
}

Eigen::Vector3d finite_point(const py::handle& value, const std::string& name) {
  // ensure() converts any sequence of numbers and returns a null array (error cleared) otherwise.
  const py::array_t<double> a = py::array_t<double, py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1 || a.shape(0) != 3) {
    throw std::invalid_argument(name + " must be three numbers x, y, z (metres), not " +
                                std::string(py::repr(value)));
  }
  const auto r = a.unchecked<1>();
  const Eigen::Vector3d p(r(0), r(1), r(2));
  if (!p.allFinite()) {
    throw std::invalid_argument(name + " must be finite, not " + std::string(py::repr(value)) +
                                " (a coordinate in metres)");
  }
  return p;
}

py::array matrix_view(const Eigen::MatrixX3d& m, const py::handle& owner) {
  // Eigen's MatrixX3d is column-major: element (i, j) at i + j * rows.
  const auto s = static_cast<py::ssize_t>(sizeof(double));
  return view({m.rows(), 3}, {s, s * m.rows()}, m.data(), owner);
}

py::array vector_view(const Eigen::VectorXd& v, const py::handle& owner) {
  return view({v.size()}, {static_cast<py::ssize_t>(sizeof(double))}, v.data(), owner);
}

py::array point_view(const Eigen::Vector3d& p, const py::handle& owner) {
  return view({3}, {static_cast<py::ssize_t>(sizeof(double))}, p.data(), owner);
}

py::array points_view(const std::vector<Eigen::Vector3d>& points, const py::handle& owner) {
  // Vector3d holds exactly three doubles (no padding), so a vector of them is an (N, 3) C-order block.
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "Vector3d is not three packed doubles");
  const auto s = static_cast<py::ssize_t>(sizeof(double));
  return view({static_cast<py::ssize_t>(points.size()), 3}, {3 * s, s},
              points.empty() ? nullptr : points.front().data(), owner);
}

}  // namespace topomap::python
