# The Python module `topomap` (pybind11): polytopes from NumPy arrays, map files and their queries, and
# the map building pipeline (topomap.build).
# Built into ${CMAKE_BINARY_DIR}/python/topomap/ (a package: __init__.py and the compiled _topomap), so that
# PYTHONPATH=${CMAKE_BINARY_DIR}/python imports it from the build tree; installed into
# ${CMAKE_INSTALL_PREFIX}/${TOPOMAP_PYTHON_INSTALL_DIR}/topomap.
include(${CMAKE_CURRENT_SOURCE_DIR}/find_python.cmake)
if(NOT TOPOMAP_PYTHON_FOUND)
  message(FATAL_ERROR "TOPOMAP_BUILD_PYTHON is ON but Python 3 (interpreter, development files, NumPy: "
                      "${Python3_EXECUTABLE}) or pybind11 was not found; install python3-dev python3-numpy "
                      "pybind11-dev (tools/install_deps.sh) or configure with -DTOPOMAP_BUILD_PYTHON=OFF")
endif()
message(STATUS "topomap Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

# Debian's layout (dist-packages, what /usr/bin/python3 reads under /usr and /usr/local); elsewhere the
# interpreter's own site-packages relative to the prefix.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(topomap_python_default_dir lib/python3/dist-packages)
else()
  set(topomap_python_default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(TOPOMAP_PYTHON_INSTALL_DIR ${topomap_python_default_dir}
    CACHE STRING "Folder under the install prefix that receives the topomap Python package")

# The static libraries go into a shared module: their code must be position independent (a property of
# the libraries, so the program and the tests link the same objects). Every library made by topomap_module
# (cmake/topomap_install.cmake), mapping's groups included.
get_property(topomap_static_libraries GLOBAL PROPERTY TOPOMAP_STATIC_LIBRARIES)
set_target_properties(${topomap_static_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(package_dir ${CMAKE_BINARY_DIR}/python/topomap)
pybind11_add_module(topomap_python MODULE NO_EXTRAS module.cpp errors.cpp arrays.cpp polytope_binding.cpp
                    map_binding.cpp build_binding.cpp)
set_target_properties(topomap_python PROPERTIES OUTPUT_NAME _topomap LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(topomap_python PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(topomap_python SYSTEM PRIVATE ${Python3_NumPy_INCLUDE_DIRS})
target_compile_definitions(topomap_python PRIVATE TOPOMAP_VERSION="${PROJECT_VERSION}")
target_link_libraries(topomap_python PRIVATE topomap::polytope topomap::mapping topomap::io topomap_warnings)

# The pure-Python part of the package, copied next to the module whenever it changes.
add_custom_command(OUTPUT ${package_dir}/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/topomap/__init__.py
                           ${package_dir}/__init__.py
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/topomap/__init__.py)
add_custom_target(topomap_python_files ALL DEPENDS ${package_dir}/__init__.py)
add_dependencies(topomap_python topomap_python_files)

install(TARGETS topomap_python LIBRARY DESTINATION ${TOPOMAP_PYTHON_INSTALL_DIR}/topomap)
install(FILES topomap/__init__.py DESTINATION ${TOPOMAP_PYTHON_INSTALL_DIR}/topomap)

# tests/python with pytest, against the build tree and the program's JSON on the same inputs.
if(TOPOMAP_BUILD_TESTS)
  add_test(NAME python_topomap
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_topomap PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;TOPOMAP_CLI=$<TARGET_FILE:topomap>;TOPOMAP_SHARED_DIR=${TOPOMAP_SHARED_DIR}"
    LABELS python TIMEOUT 600)
endif()
