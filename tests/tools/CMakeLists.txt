# End-to-end tests of the program: they run build/bin/topomap as a user would.
topomap_add_test(test_end_to_end SOURCES test_end_to_end.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_end_to_end topomap)
