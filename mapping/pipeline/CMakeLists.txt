# mapping/pipeline: the map building pipeline: frames in (frame_source), odometry, keyframes, polytopes,
# loop closure and pose-graph optimisation (keyframe_manager), the builder and a whole sequence with its
# output files and evaluation against ground truth.
add_library(topomap_mapping_pipeline STATIC
  frame_source.cpp
  polytope_factory.cpp
  odometry_scale.cpp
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

# CHOLMOD (the pose-graph solve's sparse factorisation) runs OpenMP threads; the keyframe manager caps
# them at solver_threads, since spinning threads on a shared machine cost more than they gain.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(topomap_mapping_pipeline PRIVATE OpenMP::OpenMP_CXX)
  target_compile_definitions(topomap_mapping_pipeline PRIVATE TOPOMAP_HAVE_OPENMP=1)
endif()
# The installed topomapConfig.cmake finds OpenMP for its users exactly when this build linked it.
set(TOPOMAP_USES_OPENMP "${OpenMP_CXX_FOUND}" CACHE INTERNAL "topomap_mapping_pipeline links OpenMP::OpenMP_CXX")
