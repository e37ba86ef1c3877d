find_package(GTest REQUIRED)
include(GoogleTest)

# Real data lives beside the repository, read-only; tests that need it skip with a message when it is absent.
set(TOPOMAP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder holding the shared real data and benchmarks")

# topomap_add_test(NAME SOURCES... LIBS ... [PROPERTIES ...]): one GoogleTest executable per component;
# PROPERTIES are set on each of its tests (besides TIMEOUT).
function(topomap_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE topomap_warnings ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TOPOMAP_SHARED_DIR="${TOPOMAP_SHARED_DIR}"
                                             TOPOMAP_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             TOPOMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${ARG_PROPERTIES})
endfunction()

foreach(dir io polytope posegraph mapping simulate tools viewer)
  add_subdirectory(${dir})
endforeach()
