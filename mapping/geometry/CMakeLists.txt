# mapping/geometry: what is derived from the map's point references: polytope meshes and volumes, overlap
# edges (connectivity), re-expression at new keyframe poses (reproject), the union free-space volume.
add_library(topomap_mapping_geometry STATIC
  map_geometry.cpp
  map_geometry_mesh.cpp
  connectivity.cpp
  reproject.cpp
  union_volume.cpp)
topomap_module(mapping_geometry HEADER_DIR mapping/geometry PUBLIC_HEADERS
  connectivity.hpp
  map_geometry.hpp
  map_geometry_mesh.hpp
  reproject.hpp)
target_link_libraries(topomap_mapping_geometry PUBLIC topomap_mapping_model topomap_polytope topomap_io Eigen3::Eigen
                                               PRIVATE topomap_warnings)
