find_package(CGAL REQUIRED)
find_package(Qhull REQUIRED)

topomap_add_test(test_convex_hull SOURCES test_convex_hull.cpp LIBS topomap_polytope Qhull::qhull_r)
topomap_add_test(test_chebyshev SOURCES test_chebyshev.cpp LIBS topomap_polytope)
topomap_add_test(test_generate_properties SOURCES test_generate_properties.cpp random_clouds.cpp LIBS topomap_polytope)
topomap_add_test(test_generate_regressions SOURCES test_generate_regressions.cpp LIBS topomap_polytope)
topomap_add_test(test_cgal_crosscheck SOURCES test_cgal_crosscheck.cpp random_clouds.cpp LIBS topomap_polytope CGAL::CGAL)
