# End-to-end tests of the program: they run build/bin/topomap as a user would.
# The sequence and the maps they read are made once per ctest run by the setup tests of three fixtures,
# into e2e/ in this build folder (see e2e_data.hpp); run by hand, a test program makes its own.
set(E2E_DIR ${CMAKE_CURRENT_BINARY_DIR}/e2e)
add_executable(prepare_e2e prepare_e2e.cpp)
target_include_directories(prepare_e2e PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(prepare_e2e PRIVATE topomap_warnings)
target_compile_definitions(prepare_e2e PRIVATE TOPOMAP_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(prepare_e2e PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(prepare_e2e topomap)

add_test(NAME e2e_prepare_sequence COMMAND prepare_e2e ${E2E_DIR} sequence)
add_test(NAME e2e_prepare_map COMMAND prepare_e2e ${E2E_DIR} map)
add_test(NAME e2e_prepare_interrupt COMMAND prepare_e2e ${E2E_DIR} interrupt)
set_tests_properties(e2e_prepare_sequence PROPERTIES FIXTURES_SETUP e2e_sequence TIMEOUT 900)
set_tests_properties(e2e_prepare_map PROPERTIES FIXTURES_SETUP e2e_map FIXTURES_REQUIRED e2e_sequence
                                                TIMEOUT 900)
set_tests_properties(e2e_prepare_interrupt PROPERTIES FIXTURES_SETUP e2e_interrupt
                                                      FIXTURES_REQUIRED e2e_sequence TIMEOUT 900)
# The sequence takes 360 MB: removed once every test that reads the folder has run.
add_test(NAME e2e_cleanup COMMAND ${CMAKE_COMMAND} -E rm -rf ${E2E_DIR})
set_tests_properties(e2e_cleanup PROPERTIES FIXTURES_CLEANUP "e2e_sequence;e2e_map;e2e_interrupt")

topomap_add_test(test_end_to_end SOURCES test_end_to_end.cpp LIBS nlohmann_json::nlohmann_json
                 PROPERTIES FIXTURES_REQUIRED e2e_map ENVIRONMENT TOPOMAP_E2E_DIR=${E2E_DIR})
add_dependencies(test_end_to_end topomap)

# Interrupting `topomap build`: SIGINT, SIGTERM, SIGKILL at several delays; the map file loader checks
# what is left.
topomap_add_test(test_interrupt SOURCES test_interrupt.cpp LIBS topomap_mapping nlohmann_json::nlohmann_json
                 PROPERTIES FIXTURES_REQUIRED e2e_interrupt ENVIRONMENT TOPOMAP_E2E_DIR=${E2E_DIR})
add_dependencies(test_interrupt topomap)

topomap_add_test(test_option_checks SOURCES test_option_checks.cpp LIBS CLI11::CLI11)

# export, query and simulate given bad input: clear refusals, no signal, no hang, no file lost.
topomap_add_test(test_cli_trust SOURCES test_cli_trust.cpp LIBS topomap_mapping topomap_test_support)
add_dependencies(test_cli_trust topomap)

# `topomap build` on bad input, out-of-range configurations, unwritable outputs and signals: small
# hand-made sequences, each run in a few seconds (no fixture).
topomap_add_test(test_build_trust SOURCES test_build_trust.cpp LIBS topomap_io nlohmann_json::nlohmann_json)
add_dependencies(test_build_trust topomap)
topomap_add_test(test_build_signals SOURCES test_build_signals.cpp ${PROJECT_SOURCE_DIR}/tools/build_signals.cpp
                 LIBS topomap_io nlohmann_json::nlohmann_json)
add_dependencies(test_build_signals topomap)

# `topomap corridor` on a small hand-made hallway (JSON keys, the --out document, bad paths), and
# `query MAP corridor` on a synthetic map.
topomap_add_test(test_corridor_command SOURCES test_corridor_command.cpp
                 LIBS topomap_mapping topomap_test_support nlohmann_json::nlohmann_json)
add_dependencies(test_corridor_command topomap)

# --version, the bare program, and `topomap view` without a browser (tests/viewer/ has the browser).
topomap_add_test(test_cli_basics SOURCES test_cli_basics.cpp
                 LIBS topomap_mapping topomap_test_support nlohmann_json::nlohmann_json)
add_dependencies(test_cli_basics topomap)

# export's pictures (top view, --plot-trajectory) read back: SVG as XML, PNG decoded with libpng (libpng-dev,
# tools/install_deps.sh).
find_package(PNG REQUIRED)
topomap_add_test(test_export_pictures SOURCES test_export_pictures.cpp LIBS topomap_mapping topomap_test_support PNG::PNG)
add_dependencies(test_export_pictures topomap)

# `topomap SUB --help` for every subcommand: each option with a value shows its default or is required.
topomap_add_test(test_cli_help SOURCES test_cli_help.cpp)
add_dependencies(test_cli_help topomap)

# What `topomap build` says it did: poses_source, the end-of-run table, an existing --out, the default
# results/<sequence>_<date-time> folder and its latest link.
topomap_add_test(test_build_report SOURCES test_build_report.cpp LIBS topomap_mapping nlohmann_json::nlohmann_json)
add_dependencies(test_build_report topomap)
