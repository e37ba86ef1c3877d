# mapping/place: place recognition and loop closure: Scan Context descriptors and their ring-key index,
# the correlative matcher, and loop candidates verified by registration (odometry/'s GICP).
add_library(topomap_mapping_place STATIC
  scan_context.cpp
  ring_key_index.cpp
  correlative_match.cpp
  loop_closure.cpp)
topomap_module(mapping_place HEADER_DIR mapping/place)
target_link_libraries(topomap_mapping_place PUBLIC topomap_mapping_model topomap_mapping_config Eigen3::Eigen
                                            PRIVATE topomap_warnings topomap_mapping_odometry topomap_polytope)
