# The simulator is a library so that tests can drive it without the command line.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/simulate/CMakeLists.txt)
  add_subdirectory(simulate)
endif()

# One executable; every cmd_*.cpp in this folder is a subcommand that registers itself.
file(GLOB TOPOMAP_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# The helpers of `topomap build` (its console, signals) are not commands: listed by name.
# `topomap view` carries the viewer (three.js and viewer/src) compiled in: viewer/viewer_assets.cmake.
include(${PROJECT_SOURCE_DIR}/viewer/viewer_assets.cmake)
topomap_viewer_assets(TOPOMAP_VIEWER_ASSETS)
add_executable(topomap main.cpp ${TOPOMAP_COMMAND_SOURCES} build_frames.cpp build_signals.cpp
                       ${TOPOMAP_VIEWER_ASSETS})
# `topomap --version` prints the project's version (CMakeLists.txt, project()).
target_compile_definitions(topomap PRIVATE TOPOMAP_VERSION="${PROJECT_VERSION}")
target_include_directories(topomap PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(topomap PRIVATE topomap_warnings topomap_io CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(lib topomap_simulate topomap_polytope topomap_posegraph topomap_mapping)
  if(TARGET ${lib})
    target_link_libraries(topomap PRIVATE ${lib})
  endif()
endforeach()
install(TARGETS topomap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
