cmake_minimum_required(VERSION 3.20)
# C is enabled as well as CXX: PCL's CMake config pulls VTK, whose MPI lookup needs a C compiler.
project(topomap VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Tests and benchmarks only when topomap is the project being built, not when another project pulls it in
# with add_subdirectory.
option(TOPOMAP_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(TOPOMAP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(TOPOMAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOPOMAP_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
# -march=native: faster on the build machine, but the binaries may not run on another CPU (off for portable
# builds and packages; docs/benchmarks.md has figures with and without).
option(TOPOMAP_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
# The Python module (python/): on by default when topomap is the top-level project and pybind11, Python 3's
# development files and NumPy are found (python/find_python.cmake: Debian's /usr/bin/python3 by default).
# Off in sanitizer and fuzzer trees: a sanitized module cannot be loaded by an unsanitized interpreter.
set(topomap_python_default OFF)
if((PROJECT_IS_TOP_LEVEL AND NOT TOPOMAP_SANITIZE AND NOT TOPOMAP_BUILD_FUZZERS) OR TOPOMAP_BUILD_PYTHON)
  include(python/find_python.cmake)
  set(topomap_python_default ${TOPOMAP_PYTHON_FOUND})
endif()
option(TOPOMAP_BUILD_PYTHON "Build the Python module topomap (pybind11)" ${topomap_python_default})

# Strict warnings, set once, for every target of the project (third-party headers come in as SYSTEM).
add_library(topomap_warnings INTERFACE)
target_compile_options(topomap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                                  -Wold-style-cast -Woverloaded-virtual)
target_compile_features(topomap_warnings INTERFACE cxx_std_17)

if(TOPOMAP_NATIVE)
  add_compile_options(-march=native)
  # With AVX-512, GCC 12 warns inside its own intrinsics headers (`__Y` of avx512fintrin.h "may be used
  # uninitialized", 969 times) and inside Eigen's size-checked packet paths (gebp_kernel, umeyama: array
  # bounds); none is in topomap's code, and the portable build keeps every one of these checks.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(topomap_warnings INTERFACE -Wno-maybe-uninitialized -Wno-uninitialized
                                                      -Wno-array-bounds)
  endif()
endif()
if(TOPOMAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Coverage instrumentation in every library, so that libFuzzer is guided through the readers' code.
if(TOPOMAP_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/topomap_install.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)

# Folders are modules: one static library each; the include root is the repository root,
# so headers are included as "io/kitti_sequence.hpp", "polytope/polytope.hpp", ...
foreach(module io polytope posegraph mapping)
  add_subdirectory(${module})
endforeach()
add_subdirectory(tools)
topomap_install_package()

# Code the tests, the benchmarks and the fuzz build share (the synthetic map): not part of the product.
if(TOPOMAP_BUILD_TESTS OR TOPOMAP_BUILD_BENCHMARKS OR TOPOMAP_BUILD_FUZZERS)
  add_subdirectory(tests/support)
endif()
if(TOPOMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOPOMAP_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
# After tests/: its pytest suite is registered with ctest there when tests are on.
if(TOPOMAP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
