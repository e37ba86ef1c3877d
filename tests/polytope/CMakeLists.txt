find_package(CGAL REQUIRED)
find_package(Qhull REQUIRED)

topomap_add_test(test_convex_hull SOURCES test_convex_hull.cpp LIBS topomap_polytope Qhull::qhull_r)
topomap_add_test(test_seeded_hull SOURCES test_seeded_hull.cpp LIBS topomap_polytope Qhull::qhull_r)
topomap_add_test(test_chebyshev SOURCES test_chebyshev.cpp LIBS topomap_polytope)
topomap_add_test(test_generate_properties SOURCES test_generate_properties.cpp random_clouds.cpp LIBS topomap_polytope)
topomap_add_test(test_generate_stress SOURCES test_generate_stress.cpp random_clouds.cpp LIBS topomap_polytope)
topomap_add_test(test_generate_regressions SOURCES test_generate_regressions.cpp LIBS topomap_polytope)
topomap_add_test(test_cgal_crosscheck SOURCES test_cgal_crosscheck.cpp random_clouds.cpp LIBS topomap_polytope CGAL::CGAL)
topomap_add_test(test_plane_sources SOURCES test_plane_sources.cpp random_clouds.cpp LIBS topomap_polytope)
topomap_add_test(test_polytope_command SOURCES test_polytope_command.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_polytope_command topomap)  # it runs the program
topomap_add_test(test_observation SOURCES test_observation.cpp LIBS topomap_polytope topomap_io)
topomap_add_test(test_deepest_point SOURCES test_deepest_point.cpp LIBS topomap_polytope)
topomap_add_test(test_corridor SOURCES test_corridor.cpp LIBS topomap_polytope)
# The seeding test, and the seeding on the shared corridor benchmark maps (skipped when ../shared is absent).
topomap_add_test(test_corridor_seeding SOURCES test_corridor_seeding.cpp LIBS topomap_polytope topomap_io)
# The plane reduction on hand-made scenes, and on the benchmark maps (skipped when ../shared is absent).
topomap_add_test(test_corridor_reduce SOURCES test_corridor_reduce.cpp LIBS topomap_polytope topomap_io)
topomap_add_test(test_dense_cloud SOURCES test_dense_cloud.cpp random_clouds.cpp LIBS topomap_polytope)
topomap_add_test(test_halfspace_intersection SOURCES test_halfspace_intersection.cpp LIBS topomap_polytope CGAL::CGAL)
topomap_add_test(test_halfspace_cylinder SOURCES test_halfspace_cylinder.cpp LIBS topomap_polytope)
topomap_add_test(test_convexify SOURCES test_convexify.cpp LIBS topomap_polytope topomap_io)
