# What the Python module (python/) needs: a Python 3 interpreter with its development files and NumPy, and
# pybind11's CMake config (Debian: python3-dev, python3-numpy, pybind11-dev; tools/install_deps.sh).
# Sets TOPOMAP_PYTHON_FOUND. Included by the top-level CMakeLists.txt to choose the default of
# TOPOMAP_BUILD_PYTHON, and by python/CMakeLists.txt; a second inclusion finds nothing new.
#
# The interpreter is chosen deterministically: Python3_EXECUTABLE (a cache variable; give
# -DPython3_EXECUTABLE=... for another one) defaults to the system's /usr/bin/python3 when it exists, because
# the first python3 on PATH may be a pyenv or virtualenv interpreter without NumPy (or with another ABI than
# the one the tests run with). The tests run with this same interpreter.
if(DEFINED TOPOMAP_PYTHON_FOUND)
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the topomap module is built for")
endif()
find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module NumPy)
set(TOPOMAP_PYTHON_FOUND OFF)
if(Python3_FOUND)
  # Python3_FOUND makes pybind11 use this Python3 (FindPython) rather than search for its own.
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(TOPOMAP_PYTHON_FOUND ON)
  endif()
endif()
