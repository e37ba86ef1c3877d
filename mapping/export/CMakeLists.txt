# mapping/export: views of a map for people and other programs: PLY/OBJ meshes, the SVG plan, and the data
# of the browser viewer (`topomap view`).
add_library(topomap_mapping_export STATIC
  map_export.cpp
  map_export_loops.cpp
  map_export_png.cpp
  map_export_svg.cpp
  map_export_svg_layers.cpp
  map_export_truth.cpp
  plot_trajectory_error.cpp
  map_view_data.cpp)
topomap_module(mapping_export HEADER_DIR mapping/export PUBLIC_HEADERS map_export.hpp map_export_loops.hpp
                 map_export_truth.hpp)
target_link_libraries(topomap_mapping_export
  PUBLIC topomap_mapping_geometry topomap_mapping_model Eigen3::Eigen
  PRIVATE topomap_warnings topomap_mapping_query topomap_io nlohmann_json::nlohmann_json)
