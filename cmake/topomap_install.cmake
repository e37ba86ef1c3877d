# Installation and the CMake package: `cmake --install build --prefix P` puts the libraries in P/lib, the
# public headers in P/include/topomap/<module>/ (mapping's in P/include/topomap/mapping/<group>/), the
# program in P/bin, and topomapConfig.cmake (with its version file and the exported targets topomap::io,
# ::polytope, ::posegraph, ::mapping and mapping's groups ::mapping_model, ::mapping_mapfile, ...) in
# P/lib/cmake/topomap. A consumer writes find_package(topomap CONFIG REQUIRED) and links topomap::mapping;
# the targets carry their include folders and, through find_dependency, their own dependencies.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TOPOMAP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/topomap)

# topomap_module(NAME [HEADER_DIR DIR] PUBLIC_HEADERS h...): the in-tree alias topomap::NAME, the export name,
# the include folders for the build and the install trees, and the install of the library and of its public
# headers into include/topomap/DIR (DIR defaults to NAME; mapping's groups pass mapping/GROUP). The other
# headers are internal: not installed, not to be included by users (docs/api.md). The static libraries are
# recorded in the global property TOPOMAP_STATIC_LIBRARIES (python/ makes them position independent).
function(topomap_module name)
  cmake_parse_arguments(ARG "" "HEADER_DIR" "PUBLIC_HEADERS" ${ARGN})
  if(NOT ARG_HEADER_DIR)
    set(ARG_HEADER_DIR ${name})
  endif()
  set(target topomap_${name})
  add_library(topomap::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set_property(GLOBAL APPEND PROPERTY TOPOMAP_STATIC_LIBRARIES ${target})
  endif()
  # Headers are included as "MODULE/header.hpp" (inside the tree and by users alike) or, installed, as
  # <topomap/MODULE/header.hpp>.
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/topomap>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT topomapTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(ARG_PUBLIC_HEADERS)
    install(FILES ${ARG_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/topomap/${ARG_HEADER_DIR})
    set_property(GLOBAL APPEND PROPERTY TOPOMAP_PUBLIC_HEADERS ${ARG_PUBLIC_HEADERS})
  endif()
endfunction()

# Writes the package files; called once at the end of the top-level CMakeLists.txt.
function(topomap_install_package)
  # The warnings target reaches the export as a link-only dependency of the static libraries.
  install(TARGETS topomap_warnings EXPORT topomapTargets)
  install(EXPORT topomapTargets NAMESPACE topomap:: DESTINATION ${TOPOMAP_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/topomapConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/topomapConfig.cmake
                                INSTALL_DESTINATION ${TOPOMAP_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/topomapConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/topomapConfig.cmake ${PROJECT_BINARY_DIR}/topomapConfigVersion.cmake
          DESTINATION ${TOPOMAP_INSTALL_CMAKEDIR})
endfunction()
