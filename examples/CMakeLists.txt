# Programs that use topomap as an installed package, the way another project would:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build-examples
# (tools/test.sh does this against a temporary prefix after `cmake --install`).
cmake_minimum_required(VERSION 3.20)
# C as well: PCL's config pulls VTK, whose MPI lookup needs a C compiler.
project(topomap_examples LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(topomap 0.1 CONFIG REQUIRED)

add_executable(polytope_from_cloud polytope_from_cloud.cpp)
target_link_libraries(polytope_from_cloud PRIVATE topomap::polytope topomap::io)

# Reading and querying a map needs two of mapping's groups only (no pipeline, no PCL in the link).
add_executable(map_path_query map_path_query.cpp)
target_link_libraries(map_path_query PRIVATE topomap::mapping_mapfile topomap::mapping_query)

add_executable(build_map_and_query build_map_and_query.cpp)
target_link_libraries(build_map_and_query PRIVATE topomap::mapping)
