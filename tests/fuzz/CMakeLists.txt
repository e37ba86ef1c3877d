# libFuzzer targets for the readers (docs/reliability.md, "Fuzzing"): bin/fuzz_map_file, fuzz_g2o,
# fuzz_kitti_bin, fuzz_kitti_text, fuzz_ply, fuzz_pcd. Configure with clang, -DTOPOMAP_BUILD_FUZZERS=ON and
# -DTOPOMAP_SANITIZE=ON for -fsanitize=fuzzer,address,undefined (the libraries get -fsanitize=fuzzer-no-link
# from the top level).
# tools/fuzz.sh fuzzes them; ctest replays their seed corpora and kept crash inputs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "TOPOMAP_BUILD_FUZZERS: libFuzzer needs clang, the compiler is ${CMAKE_CXX_COMPILER_ID}: "
                 "fuzz targets skipped")
  return()
endif()
if(NOT TOPOMAP_SANITIZE)
  message(STATUS "TOPOMAP_BUILD_FUZZERS without TOPOMAP_SANITIZE: the fuzz targets catch crashes and "
                 "exceptions only, not memory errors or undefined behaviour")
endif()
find_package(nlohmann_json 3.10 REQUIRED)

# The map file's decoder and encoder without the rest of topomap_mapping: its sources compiled again here,
# because the whole library would also build PCL registration and the polytope generator for nothing.
add_library(topomap_fuzz_map_file STATIC
  ${PROJECT_SOURCE_DIR}/mapping/mapfile/map_file_bytes.cpp
  ${PROJECT_SOURCE_DIR}/mapping/mapfile/map_file_read.cpp
  ${PROJECT_SOURCE_DIR}/mapping/mapfile/map_file_read_header.cpp
  ${PROJECT_SOURCE_DIR}/mapping/mapfile/map_file_read_polytopes.cpp
  ${PROJECT_SOURCE_DIR}/mapping/mapfile/map_file_write.cpp)
target_include_directories(topomap_fuzz_map_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(topomap_fuzz_map_file PUBLIC topomap_io Eigen3::Eigen nlohmann_json::nlohmann_json
                                            PRIVATE topomap_warnings)

# topomap_add_fuzzer(NAME LIBS ...): bin/fuzz_NAME from fuzz_NAME.cpp, and a test replaying every file of
# corpus/NAME and regressions/NAME once.
function(topomap_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE topomap_warnings ${ARG_LIBS})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*
                                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  # Given files (not folders), libFuzzer runs each once and exits; without any it would start fuzzing.
  if(inputs)
    add_test(NAME ${target}_replay COMMAND ${target} ${inputs})
    set_tests_properties(${target}_replay PROPERTIES TIMEOUT 300)
  endif()
endfunction()

topomap_add_fuzzer(map_file LIBS topomap_fuzz_map_file)
topomap_add_fuzzer(g2o LIBS topomap_posegraph)
topomap_add_fuzzer(kitti_bin LIBS topomap_io)
topomap_add_fuzzer(kitti_text LIBS topomap_io)
topomap_add_fuzzer(ply LIBS topomap_io)
topomap_add_fuzzer(pcd LIBS topomap_io)

# The program that made corpus/map_file (built on request only: ninja make_map_seeds).
add_executable(make_map_seeds EXCLUDE_FROM_ALL make_map_seeds.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/synthetic_map.cpp
  ${PROJECT_SOURCE_DIR}/mapping/geometry/connectivity.cpp
  ${PROJECT_SOURCE_DIR}/mapping/geometry/map_geometry.cpp
  ${PROJECT_SOURCE_DIR}/mapping/geometry/map_geometry_mesh.cpp
  ${PROJECT_SOURCE_DIR}/mapping/model/topo_map.cpp)
target_link_libraries(make_map_seeds PRIVATE topomap_warnings topomap_fuzz_map_file topomap_polytope)
set_target_properties(make_map_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
