# The viewer of `topomap view` (tools/cmd_view.cpp): viewer/src/main.js is bundled with three.js (from
# viewer/node_modules, installed by `npm ci --prefix viewer`, see tools/install_deps.sh) into one minified
# script by esbuild (viewer/build.mjs), and that script, the page template and the style are compiled
# into the program (viewer/embed_assets.cmake), so that an installed topomap needs no file beside it.
#
# topomap_viewer_assets(VAR): sets VAR to the generated .cpp to add to the program's sources.
function(topomap_viewer_assets var)
  set(viewer ${PROJECT_SOURCE_DIR}/viewer)
  find_program(TOPOMAP_NODE node)
  if(NOT TOPOMAP_NODE)
    message(FATAL_ERROR "topomap view needs Node.js to bundle the viewer at build time: run "
                        "tools/install_deps.sh (Debian packages nodejs and npm, then npm ci --prefix viewer)")
  endif()
  foreach(module three esbuild)
    if(NOT EXISTS ${viewer}/node_modules/${module}/package.json)
      message(FATAL_ERROR "viewer/node_modules/${module} is missing: run tools/install_deps.sh (it runs "
                          "`npm ci --prefix viewer`, which installs the versions of viewer/package-lock.json)")
    endif()
  endforeach()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/viewer)
  file(GLOB sources CONFIGURE_DEPENDS ${viewer}/src/*.js)
  add_custom_command(
    OUTPUT ${out}/viewer.js
    COMMAND ${TOPOMAP_NODE} ${viewer}/build.mjs ${out}/viewer.js
    DEPENDS ${sources} ${viewer}/build.mjs ${viewer}/package-lock.json
    COMMENT "Bundling the viewer with three.js (esbuild)"
    VERBATIM)
  add_custom_command(
    OUTPUT ${out}/viewer_assets.cpp
    COMMAND ${CMAKE_COMMAND} -DHTML=${viewer}/src/viewer.html -DCSS=${viewer}/src/viewer.css
            -DJS=${out}/viewer.js -DOUT=${out}/viewer_assets.cpp -P ${viewer}/embed_assets.cmake
    DEPENDS ${out}/viewer.js ${viewer}/src/viewer.html ${viewer}/src/viewer.css ${viewer}/embed_assets.cmake
    COMMENT "Embedding the viewer in the program"
    VERBATIM)
  # The bundle is one string literal of about 580 kB: clang's -Wpedantic warns that the standard only
  # requires compilers to accept 65536 characters (GCC and clang both take it). Generated text, so the
  # warning is turned off for this one file rather than splitting the script.
  set_source_files_properties(${out}/viewer_assets.cpp PROPERTIES COMPILE_OPTIONS "-Wno-overlength-strings")
  set(${var} ${out}/viewer_assets.cpp PARENT_SCOPE)
endfunction()
