# mapping/odometry: frame-to-frame motion from the lidar alone: voxel filter, the ICP odometry on a voxel
# hash map (after KISS-ICP, in parallel with oneTBB) and the PCL GICP registration. Knows nothing of the
# map; PCL stays inside registration.cpp.
find_package(PCL 1.13 REQUIRED COMPONENTS common registration kdtree)
# oneTBB (Debian libtbb-dev): the ICP odometry's correspondence search runs in parallel.
find_package(TBB REQUIRED)

add_library(topomap_mapping_odometry STATIC
  voxel_filter.cpp
  voxel_hash_map.cpp
  adaptive_threshold.cpp
  icp_registration.cpp
  icp_odometry.cpp
  registration.cpp
  scan_odometry.cpp)
topomap_module(mapping_odometry HEADER_DIR mapping/odometry PUBLIC_HEADERS scan_odometry.hpp)
target_link_libraries(topomap_mapping_odometry PUBLIC topomap_mapping_config Eigen3::Eigen
                                               PRIVATE topomap_warnings TBB::tbb)
target_include_directories(topomap_mapping_odometry SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(topomap_mapping_odometry PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(topomap_mapping_odometry PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_REGISTRATION_LIBRARIES}
                                                       ${PCL_KDTREE_LIBRARIES})
# GICP's k-d tree (single_query_kdtree.hpp) uses FLANN's header-only index directly; those headers call LZ4
# (FLANN's serialisation), which libflann-dev brings.
find_library(TOPOMAP_LZ4_LIBRARY lz4 REQUIRED)
target_link_libraries(topomap_mapping_odometry PRIVATE ${TOPOMAP_LZ4_LIBRARY})
# GCC 12 reports -Warray-bounds false positives inside Eigen's SSE code as PCL instantiates it.
set_source_files_properties(registration.cpp PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds")
