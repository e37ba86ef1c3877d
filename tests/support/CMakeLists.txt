# tests/support: code the tests, the benchmarks and the fuzz build share, outside the product libraries.
# The headers beside it (temp_dir.hpp, error_of.hpp, ...) are header-only and need no target.
# topomap_test_support: mapping::make_synthetic_map, a grid of box-shaped polytopes with their overlap edges.
add_library(topomap_test_support STATIC synthetic_map.cpp)
target_include_directories(topomap_test_support PUBLIC ${PROJECT_SOURCE_DIR})
# It needs the data model and the derived geometry only (no PCL, no pipeline): make_map_seeds links it too.
target_link_libraries(topomap_test_support PUBLIC topomap_mapping_geometry topomap_mapping_model
                                           PRIVATE topomap_warnings)
# topomap_cgal_union: CGAL's exact corefinement union of map polytopes, the reference of the union-volume
# test and bench_union_volume (CGAL in this one .cpp; built only for those two, it compiles slowly).
find_package(CGAL REQUIRED)
add_library(topomap_cgal_union STATIC EXCLUDE_FROM_ALL cgal_union.cpp)
target_include_directories(topomap_cgal_union PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(topomap_cgal_union PUBLIC topomap_mapping_geometry topomap_mapping_model
                                         PRIVATE topomap_warnings CGAL::CGAL)
