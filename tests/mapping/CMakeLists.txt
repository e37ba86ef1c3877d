# One test program per component: every test_*.cpp here.
file(GLOB TOPOMAP_MAPPING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The odometry and odometry-scale tests ray-cast their scans with the simulator's lidar.
set(TOPOMAP_SIMULATED_SCAN_TESTS test_icp_odometry test_odometry_scale)
# GICP's k-d tree is checked against PCL's own (PCL and FLANN headers: the odometry group's include dirs).
set(TOPOMAP_PCL_TESTS test_single_query_kdtree)
find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree)
# The union volume is checked against CGAL's exact corefinement union.
set(TOPOMAP_CGAL_TESTS test_union_volume)
foreach(source ${TOPOMAP_MAPPING_TESTS})
  get_filename_component(name ${source} NAME_WE)
  if(name IN_LIST TOPOMAP_CGAL_TESTS)
    topomap_add_test(${name}_mapping SOURCES ${source} LIBS topomap_mapping topomap_test_support topomap_cgal_union)
  elseif(name IN_LIST TOPOMAP_PCL_TESTS)
    topomap_add_test(${name}_mapping SOURCES ${source}
                     LIBS ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_COMMON_LIBRARIES} ${TOPOMAP_LZ4_LIBRARY})
    target_include_directories(${name}_mapping SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_compile_definitions(${name}_mapping PRIVATE ${PCL_DEFINITIONS})
  elseif(name IN_LIST TOPOMAP_SIMULATED_SCAN_TESTS)
    topomap_add_test(${name}_mapping SOURCES ${source} LIBS topomap_mapping topomap_test_support topomap_simulate)
  else()
    topomap_add_test(${name}_mapping SOURCES ${source} LIBS topomap_mapping topomap_test_support)
  endif()
endforeach()

# mapping/'s groups include only the groups below them (docs/architecture.md); a CMake script, no build.
add_test(NAME mapping_group_includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_group_includes.cmake)
