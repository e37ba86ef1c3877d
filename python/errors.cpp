// C++ exceptions as Python exceptions, with the C++ message unchanged: io::IoError (a file could not be
// read or is malformed; "FILE:LINE: msg" / "FILE: byte N: msg") becomes topomap.IoError, a subclass of
// OSError; std::invalid_argument ValueError; std::out_of_range IndexError; any other std::exception
// RuntimeError (the last three are pybind11's own translations).
#include "io/error.hpp"
#include "python/bindings.hpp"

namespace topomap::python {

void register_errors(py::module_& m) {
  py::register_exception<io::IoError>(m, "IoError", PyExc_OSError);
}

}  // namespace topomap::python
