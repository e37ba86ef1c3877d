# mapping/mapfile: the map file (docs/formats.md): its byte layout, the checked decoder and the encoder,
# and the atomic save. Needs only the data model and io/ (the fuzz target links this library alone).
add_library(topomap_mapping_mapfile STATIC
  map_file_bytes.cpp
  map_file_read.cpp
  map_file_read_header.cpp
  map_file_read_polytopes.cpp
  map_file_save.cpp
  map_file_write.cpp)
topomap_module(mapping_mapfile HEADER_DIR mapping/mapfile PUBLIC_HEADERS map_file.hpp)
target_link_libraries(topomap_mapping_mapfile PUBLIC topomap_mapping_model topomap_io nlohmann_json::nlohmann_json
                                              PRIVATE topomap_warnings)
