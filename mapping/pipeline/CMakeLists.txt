# mapping/pipeline: the map building pipeline: frames in (frame_source), odometry, keyframes, polytopes,
# loop closure and pose-graph optimisation (keyframe_manager), the builder and a whole sequence with its
# output files and evaluation against ground truth.
add_library(topomap_mapping_pipeline STATIC
  frame_source.cpp
  polytope_factory.cpp
  keyframe_manager.cpp
  map_builder.cpp
  build_sequence.cpp
  build_outputs.cpp
  build_folder.cpp
  build_summary.cpp
  evaluation.cpp
  evaluation_metrics.cpp
  evaluation_trajectory.cpp
  revisit.cpp
  kitti_drift.cpp)
topomap_module(mapping_pipeline HEADER_DIR mapping/pipeline PUBLIC_HEADERS
  keyframe_manager.hpp
  evaluation.hpp
  frame_source.hpp
  map_builder.hpp
  build_sequence.hpp)
target_link_libraries(topomap_mapping_pipeline
  PUBLIC topomap_mapping_odometry topomap_mapping_geometry topomap_mapping_model topomap_mapping_config topomap_io
         Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE topomap_warnings topomap_mapping_place topomap_mapping_mapfile topomap_polytope topomap_posegraph)
