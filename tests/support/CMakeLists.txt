# tests/support: code the tests, the benchmarks and the fuzz build share, outside the product libraries.
# The headers beside it (temp_dir.hpp, error_of.hpp, ...) are header-only and need no target.
# topomap_test_support: mapping::make_synthetic_map, a grid of box-shaped polytopes with their overlap edges.
add_library(topomap_test_support STATIC synthetic_map.cpp)
target_include_directories(topomap_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(topomap_test_support PUBLIC topomap_mapping PRIVATE topomap_warnings)
