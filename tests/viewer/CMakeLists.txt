# `topomap view` in a real browser: Debian's chromium, headless, driven by playwright-core (a
# devDependency in viewer/package.json). Skipped (exit 77) when chromium is not installed.
find_program(TOPOMAP_CHROMIUM NAMES chromium chromium-browser)
if(NOT TOPOMAP_CHROMIUM)
  set(TOPOMAP_CHROMIUM /usr/bin/chromium)  # the test says it is missing and skips
endif()
add_test(NAME viewer_browser
         COMMAND ${TOPOMAP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_viewer.mjs --topomap $<TARGET_FILE:topomap>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/work --chromium ${TOPOMAP_CHROMIUM}
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/viewer.png)
set_tests_properties(viewer_browser PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
