# mapping/: the deformable topological map and the pipeline that builds it, one folder and one static
# library per concern (docs/architecture.md draws the graph; every arrow points down this list):
#   model     keyframes, polytopes as point references, the map             (nothing of mapping/)
#   config    MappingConfig and its YAML                                       (nothing of mapping/)
#   mapfile   the map file: layout, decoder, encoder, atomic save              -> model
#   geometry  meshes, volumes, overlap edges, reproject, union volume          -> model
#   query     containing polytope, path, corridor, reports, JSON for planners  -> geometry, model
#   export    PLY/OBJ/SVG and the viewer's data                                -> query, geometry, model
#   odometry  voxel filter, ICP odometry, PCL GICP registration                -> config
#   place     Scan Context, ring-key index, correlative match, loop closure    -> odometry, config, model
#   pipeline  keyframes, polytopes, the builder, a whole sequence, evaluation  -> place, odometry, mapfile,
#                                                                                 geometry, config, model
# Headers are included as "mapping/GROUP/NAME.hpp". Each group lists its sources.
foreach(group model config mapfile geometry query export odometry place pipeline)
  add_subdirectory(${group})
endforeach()

# topomap::mapping, what tools/, python/, the examples and an installed package's users link: every group
# (and, as before the split, polytope/, posegraph/ and io/).
add_library(topomap_mapping INTERFACE)
topomap_module(mapping)
target_link_libraries(topomap_mapping INTERFACE
  topomap_mapping_model
  topomap_mapping_config
  topomap_mapping_mapfile
  topomap_mapping_geometry
  topomap_mapping_query
  topomap_mapping_export
  topomap_mapping_odometry
  topomap_mapping_place
  topomap_mapping_pipeline
  topomap_polytope topomap_posegraph topomap_io)

# Map file load and query speed on a synthetic 1000-polytope map (docs/benchmarks.md).
if(TOPOMAP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_map_query bench/bench_map_query.cpp)
  target_include_directories(bench_map_query PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_map_query PRIVATE topomap_warnings topomap_mapping topomap_test_support
                                        benchmark::benchmark)
endif()

# Deformation speed (reproject, connectivity; 1000 and 10 000 polytopes) and place recognition speed.
if(TOPOMAP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  foreach(bench bench_reproject bench_place)
    add_executable(${bench} bench/${bench}.cpp)
    target_include_directories(${bench} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${bench} PRIVATE topomap_warnings topomap_mapping topomap_test_support
                                            benchmark::benchmark)
  endforeach()
endif()

# The union volume of a map file, the product's decomposition against CGAL's corefinement (--cgal).
if(TOPOMAP_BUILD_BENCHMARKS)
  add_executable(bench_union_volume bench/bench_union_volume.cpp)
  target_include_directories(bench_union_volume PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_union_volume PRIVATE topomap_warnings topomap_mapping topomap_cgal_union)
endif()

# Odometry speed, icp against gicp (docs/benchmarks.md, "Lidar odometry"): a plain program, no framework.
if(TOPOMAP_BUILD_BENCHMARKS)
  add_executable(bench_odometry bench/bench_odometry.cpp)
  target_include_directories(bench_odometry PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_odometry PRIVATE topomap_warnings topomap_mapping)
endif()
