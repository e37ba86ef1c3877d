# One test program per component: every test_*.cpp here.
file(GLOB TOPOMAP_MAPPING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${TOPOMAP_MAPPING_TESTS})
  get_filename_component(name ${source} NAME_WE)
  topomap_add_test(${name}_mapping SOURCES ${source} LIBS topomap_mapping)
endforeach()
