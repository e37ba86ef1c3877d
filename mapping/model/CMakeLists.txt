# mapping/model: what a map is: keyframes (pose, body-frame points), polytopes as references to keyframe
# points, and the map that holds them with its overlap edges. Below every other group of mapping/.
add_library(topomap_mapping_model STATIC topo_map.cpp)
topomap_module(mapping_model HEADER_DIR mapping/model PUBLIC_HEADERS keyframe.hpp map_polytope.hpp topo_map.hpp)
target_link_libraries(topomap_mapping_model PUBLIC Eigen3::Eigen PRIVATE topomap_warnings)
