# topomap_polytope: convex point-free polytopes from point clouds. Depends on Eigen only (qhull and CGAL
# privately: CGAL in halfspace_intersection_exact.cpp only).
find_package(Qhull REQUIRED)
find_package(CGAL REQUIRED)  # the exact fallback of the halfspace intersection (one .cpp)

add_library(topomap_polytope STATIC
  box.cpp
  chebyshev.cpp
  convex_hull.cpp
  convex_hull_compute.cpp
  convex_hull_mesh.cpp
  convexify.cpp
  convexify_orient.cpp
  corridor.cpp
  corridor_check.cpp
  corridor_grid.cpp
  corridor_path.cpp
  corridor_piece.cpp
  deepest_point.cpp
  deepest_point_moves.cpp
  enlarge.cpp
  observation.cpp
  options_check.cpp
  plane_rebuild.cpp
  generate.cpp
  generate_large.cpp
  generate_star.cpp
  halfspace_intersection.cpp
  halfspace_intersection_check.cpp
  halfspace_intersection_exact.cpp
  polytope.cpp
  qhull_hull.cpp
  redundancy.cpp
  relax.cpp
  turn.cpp
  split.cpp
  clip_volume.cpp
  seeded_hull.cpp
  sphere_flip.cpp
  verify_repair.cpp)
# The headers a user of topomap::polytope includes (installed); the others are internal.
topomap_module(polytope PUBLIC_HEADERS
  polytope.hpp
  plane.hpp
  box.hpp
  chebyshev.hpp
  corridor.hpp
  deepest_point.hpp
  halfspace_intersection.hpp
  observation.hpp
  plane_rebuild.hpp)
target_link_libraries(topomap_polytope PUBLIC Eigen3::Eigen PRIVATE topomap_warnings Qhull::qhull_r CGAL::CGAL)

if(TOPOMAP_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_polytope.cpp)
  find_package(benchmark REQUIRED)
  add_executable(bench_polytope bench/bench_polytope.cpp)
  target_include_directories(bench_polytope PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_polytope PRIVATE topomap_warnings topomap_polytope topomap_io benchmark::benchmark)
  target_compile_definitions(bench_polytope PRIVATE TOPOMAP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
# The safe-flight-corridor benchmark on ../shared/bench/corridor (a plain program: one table, both modes).
if(TOPOMAP_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_corridor.cpp)
  add_executable(bench_corridor bench/bench_corridor.cpp)
  target_include_directories(bench_corridor PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_corridor PRIVATE topomap_warnings topomap_polytope topomap_io)
  target_compile_definitions(bench_corridor PRIVATE TOPOMAP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
