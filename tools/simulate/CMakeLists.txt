# tools/simulate/: a procedural street world, a ray-cast lidar and a drifting odometry, written as a
# KITTI-format sequence with ground truth (the `topomap simulate` subcommand and the tests use it).
find_package(Threads REQUIRED)

add_library(topomap_simulate STATIC
  bvh.cpp
  bvh_query.cpp
  calibration.cpp
  ground.cpp
  ground_passes.cpp
  height_reconcile.cpp
  lidar.cpp
  odometry_drift.cpp
  path_samples.cpp
  patches.cpp
  scan_writer.cpp
  simulator.cpp
  surface_samples.cpp
  trajectory.cpp
  world_json.cpp
  world_layout.cpp)
target_include_directories(topomap_simulate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(topomap_simulate PUBLIC topomap_io Eigen3::Eigen
                                       PRIVATE topomap_warnings nlohmann_json::nlohmann_json Threads::Threads)
# Where the default trajectory (KITTI 00 ground truth) is looked for first.
target_compile_definitions(topomap_simulate PRIVATE TOPOMAP_SIMULATE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
