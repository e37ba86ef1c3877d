# mapping/query: questions asked of a loaded map: containing polytope, nearest free point, path, corridor,
# the `query` reports and summary, and the map's JSON for planners.
add_library(topomap_mapping_query STATIC
  map_query.cpp
  map_query_corridor.cpp
  map_query_path.cpp
  map_query_report.cpp
  map_summary.cpp
  map_json.cpp)
topomap_module(mapping_query HEADER_DIR mapping/query PUBLIC_HEADERS map_query.hpp map_json.hpp)
target_link_libraries(topomap_mapping_query
  PUBLIC topomap_mapping_geometry topomap_mapping_model Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE topomap_warnings topomap_polytope yaml-cpp)
