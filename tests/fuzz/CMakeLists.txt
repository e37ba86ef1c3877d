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

# The map file target is linked as it is (mapping/mapfile: the decoder, the encoder and the atomic save, on
# the data model and io/ only): no PCL registration, no polytope generator, and no source compiled twice.
topomap_add_fuzzer(map_file LIBS topomap_mapping_mapfile)
topomap_add_fuzzer(g2o LIBS topomap_posegraph)
topomap_add_fuzzer(kitti_bin LIBS topomap_io)
topomap_add_fuzzer(kitti_text LIBS topomap_io)
topomap_add_fuzzer(ply LIBS topomap_io)
topomap_add_fuzzer(pcd LIBS topomap_io)

# The program that made corpus/map_file (built on request only: ninja make_map_seeds), from the synthetic
# map of tests/support.
add_executable(make_map_seeds EXCLUDE_FROM_ALL make_map_seeds.cpp)
target_include_directories(make_map_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(make_map_seeds PRIVATE topomap_warnings topomap_test_support topomap_mapping_mapfile
                                             topomap_mapping_geometry nlohmann_json::nlohmann_json)
set_target_properties(make_map_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
