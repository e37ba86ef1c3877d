# The simulator is a library so that tests can drive it without the command line.
add_subdirectory(simulate)

# One executable; every cmd_*.cpp is a subcommand that registers itself (command_registry.hpp), listed here
# by name. A command file left out of the list would compile nowhere and its subcommand would be missing
# without an error, so configuring stops when a tools/cmd_*.cpp is not in it.
set(TOPOMAP_COMMAND_SOURCES
  cmd_build.cpp
  cmd_corridor.cpp
  cmd_export.cpp
  cmd_pgo.cpp
  cmd_polytope.cpp
  cmd_query.cpp
  cmd_simulate.cpp
  cmd_view.cpp)
file(GLOB topomap_command_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
foreach(file ${topomap_command_files})
  if(NOT file IN_LIST TOPOMAP_COMMAND_SOURCES)
    message(FATAL_ERROR "tools/${file} is not in TOPOMAP_COMMAND_SOURCES (tools/CMakeLists.txt): add it there")
  endif()
endforeach()
# The helpers of `topomap build` (its console, signals) are not commands.
# `topomap view` carries the viewer (three.js and viewer/src) compiled in: viewer/viewer_assets.cmake.
include(${PROJECT_SOURCE_DIR}/viewer/viewer_assets.cmake)
topomap_viewer_assets(TOPOMAP_VIEWER_ASSETS)
add_executable(topomap main.cpp ${TOPOMAP_COMMAND_SOURCES} build_frames.cpp build_signals.cpp
                       ${TOPOMAP_VIEWER_ASSETS})
# `topomap --version` prints the project's version (CMakeLists.txt, project()).
target_compile_definitions(topomap PRIVATE TOPOMAP_VERSION="${PROJECT_VERSION}")
target_include_directories(topomap PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(topomap PRIVATE topomap_warnings topomap_simulate topomap_polytope topomap_posegraph
                                      topomap_mapping topomap_io CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS topomap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
