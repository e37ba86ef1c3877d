# mapping/config: MappingConfig, the parameters of the whole pipeline (odometry, keyframes, polytopes, loop
# closure), read from and written to YAML. Used by odometry/, place/ and pipeline/.
add_library(topomap_mapping_config STATIC config.cpp config_keys.cpp config_table.cpp)
topomap_module(mapping_config HEADER_DIR mapping/config PUBLIC_HEADERS config.hpp)
target_link_libraries(topomap_mapping_config PUBLIC topomap_polytope Eigen3::Eigen PRIVATE topomap_warnings topomap_io yaml-cpp)
