# topomap_mapping: the deformable topological map and the pipeline that builds it (map_builder,
# build_sequence). Uses polytope/, posegraph/ and io/; used by tools/, python/ and library users. Every .cpp in this folder is part of the library; PCL registration stays inside
# registration.cpp.
find_package(PCL 1.13 REQUIRED COMPONENTS common registration kdtree)
# oneTBB (Debian libtbb-dev): the ICP odometry's correspondence search runs in parallel.
find_package(TBB REQUIRED)

file(GLOB TOPOMAP_MAPPING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(topomap_mapping STATIC ${TOPOMAP_MAPPING_SOURCES})
# The headers a user of topomap::mapping includes (installed); the others are internal.
topomap_module(mapping PUBLIC_HEADERS
  config.hpp
  keyframe.hpp
  map_polytope.hpp
  topo_map.hpp
  keyframe_manager.hpp
  scan_odometry.hpp
  reproject.hpp
  connectivity.hpp
  map_geometry.hpp
  map_geometry_mesh.hpp
  map_file.hpp
  map_query.hpp
  map_json.hpp
  map_export.hpp
  map_export_loops.hpp
  map_export_truth.hpp
  evaluation.hpp
  frame_source.hpp
  map_builder.hpp
  build_sequence.hpp)
target_link_libraries(topomap_mapping
  PUBLIC topomap_polytope topomap_posegraph topomap_io Eigen3::Eigen
  PRIVATE topomap_warnings nlohmann_json::nlohmann_json yaml-cpp TBB::tbb)
target_include_directories(topomap_mapping SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(topomap_mapping PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(topomap_mapping PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_REGISTRATION_LIBRARIES}
                                              ${PCL_KDTREE_LIBRARIES})
# GCC 12 reports -Warray-bounds false positives inside Eigen's SSE code as PCL instantiates it.
set_source_files_properties(registration.cpp PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds")

# Map file load and query speed on a synthetic 1000-polytope map (docs/benchmarks.md).
if(TOPOMAP_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_map_query.cpp)
  find_package(benchmark REQUIRED)
  add_executable(bench_map_query bench/bench_map_query.cpp)
  target_include_directories(bench_map_query PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_map_query PRIVATE topomap_warnings topomap_mapping benchmark::benchmark)
endif()

# Deformation speed (reproject, connectivity; 1000 and 10 000 polytopes) and place recognition speed.
if(TOPOMAP_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_reproject.cpp)
  find_package(benchmark REQUIRED)
  foreach(bench bench_reproject bench_place)
    add_executable(${bench} bench/${bench}.cpp)
    target_include_directories(${bench} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${bench} PRIVATE topomap_warnings topomap_mapping benchmark::benchmark)
  endforeach()
endif()

# Odometry speed, icp against gicp (docs/benchmarks.md, "Lidar odometry"): a plain program, no framework.
if(TOPOMAP_BUILD_BENCHMARKS)
  add_executable(bench_odometry bench/bench_odometry.cpp)
  target_include_directories(bench_odometry PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_odometry PRIVATE topomap_warnings topomap_mapping)
endif()
