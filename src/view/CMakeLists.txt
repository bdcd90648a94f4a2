# The HTML viewer (`jetridge view`): the writer and readers here, and the browser script
# (viewer/src, three.js) bundled by esbuild from viewer/node_modules (`npm ci` in viewer/,
# which scripts/build.sh runs) and embedded into the library. Without node or node_modules,
# everything else builds and `jetridge view` says how to get the script.
target_sources(jetridge PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer_html.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_inputs.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/graph.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lod.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer_bundle.cpp)
find_package(ZLIB REQUIRED)
# meshoptimizer: the coarse copy of a large mesh (lod.cpp).
find_package(meshoptimizer REQUIRED)
target_link_libraries(jetridge PRIVATE ZLIB::ZLIB meshoptimizer::meshoptimizer)
find_program(NODE_EXECUTABLE node)
set(viewer_dir ${CMAKE_SOURCE_DIR}/viewer)
if(NODE_EXECUTABLE AND EXISTS ${viewer_dir}/node_modules/three/package.json AND EXISTS ${viewer_dir}/node_modules/esbuild/package.json)
  set(bundle ${CMAKE_BINARY_DIR}/viewer/viewer.js)
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${viewer_dir}/src/*.js)
  add_custom_command(OUTPUT ${bundle}
    COMMAND ${NODE_EXECUTABLE} ${viewer_dir}/build.mjs ${bundle}
    DEPENDS ${viewer_sources} ${viewer_dir}/build.mjs ${viewer_dir}/package-lock.json
    WORKING_DIRECTORY ${viewer_dir}
    COMMENT "viewer: bundling viewer/src with three.js (esbuild)"
    VERBATIM)
  add_custom_target(jetridge_viewer_bundle DEPENDS ${bundle})
  add_dependencies(jetridge jetridge_viewer_bundle)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/viewer_bundle.cpp TARGET_DIRECTORY jetridge PROPERTIES
    OBJECT_DEPENDS ${bundle} COMPILE_DEFINITIONS "JETRIDGE_VIEWER_JS=\"${bundle}\"")
else()
  message(WARNING "viewer: node or viewer/node_modules missing (npm ci in viewer/): `jetridge view` will be unavailable")
endif()
