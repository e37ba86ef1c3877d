# io/: raw formats: KITTI sequences (scans, poses, calib, times), single clouds, trajectories.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)

add_library(topomap_io STATIC
  error.cpp
  atomic_file.cpp
  text_parsing.cpp
  cloud_file.cpp
  cloud_file_pcd_ply.cpp
  cloud_binary.cpp
  cloud_ascii.cpp
  cloud_header.cpp
  cloud_header_pcd.cpp
  cloud_header_ply.cpp
  kitti_files.cpp
  kitti_sequence.cpp
  trajectory_file.cpp)
# The headers a user of topomap::io includes (installed); the others are internal.
topomap_module(io PUBLIC_HEADERS
  atomic_file.hpp
  cloud_file.hpp
  error.hpp
  kitti_files.hpp
  kitti_sequence.hpp
  point_cloud.hpp
  trajectory_file.hpp)
target_link_libraries(topomap_io PUBLIC Eigen3::Eigen PRIVATE topomap_warnings)
# PCL stays private: only cloud_binary.cpp sees its headers (for LZF, PCD binary_compressed).
target_include_directories(topomap_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(topomap_io PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES})
