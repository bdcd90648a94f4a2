# jet_bench: jetridge against CGAL's Monge_via_jet_fitting, side by side.
# CGAL (Debian's libcgal-dev, header-only) is used here only, never by the library.
# Not part of the test suite: no add_test; build and run it by hand:
#   cmake --build build --target jet_bench && build/bench/jet_bench
# polysurf_bench: the exact ridge polynomial by jetridge (FLINT) and by Singular (Debian's
# `singular`, run as a separate process, used only here), side by side. Needs no CGAL:
#   cmake --build build --target polysurf_bench && build/bench/polysurf_bench
add_executable(polysurf_bench polysurf_bench.cpp)
target_link_libraries(polysurf_bench PRIVATE jetridge nlohmann_json::nlohmann_json)
target_compile_definitions(polysurf_bench PRIVATE JETRIDGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# study_singular: the study-point polynomials (A-D, B, C, a, b, a', b', P, P_u) of a surface as
# Singular input, for bench/study_singular.sh (Singular's Gröbner bases on the study systems).
#   cmake --build build --target study_singular && bench/study_singular.sh
add_executable(study_singular study_singular.cpp)
target_link_libraries(study_singular PRIVATE jetridge)
target_compile_definitions(study_singular PRIVATE JETRIDGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

find_package(CGAL QUIET)
if(NOT CGAL_FOUND)
  message(STATUS "jet_bench: CGAL not found, the benchmark is skipped")
  return()
endif()

# CGAL's sample meshes, from the Debian tarball, extracted into the build dir
# when the benchmark is built (never copied into the repository).
set(JET_BENCH_TARBALL "" CACHE FILEPATH "CGAL's data.tar.gz (Debian: libcgal-dev or libcgal-demo)")
if(NOT JET_BENCH_TARBALL)
  foreach(candidate /usr/share/doc/libcgal-dev/data.tar.gz /usr/share/doc/libcgal-demo/data.tar.gz)
    if(EXISTS ${candidate})
      set(JET_BENCH_TARBALL ${candidate})
      break()
    endif()
  endforeach()
endif()
set(JET_BENCH_MESHES ChineseDragon-10kv armadillo bunny00 refined_elephant)
set(JET_BENCH_DATA ${CMAKE_CURRENT_BINARY_DIR}/data/meshes)
set(mesh_files "")
set(mesh_members "")
foreach(name ${JET_BENCH_MESHES})
  list(APPEND mesh_files ${JET_BENCH_DATA}/${name}.off)
  list(APPEND mesh_members data/meshes/${name}.off)
endforeach()
if(JET_BENCH_TARBALL AND EXISTS ${JET_BENCH_TARBALL})
  add_custom_command(OUTPUT ${mesh_files}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}
    COMMAND tar -xzf ${JET_BENCH_TARBALL} -C ${CMAKE_CURRENT_BINARY_DIR} ${mesh_members}
    COMMAND ${CMAKE_COMMAND} -E touch ${mesh_files}
    DEPENDS ${JET_BENCH_TARBALL}
    COMMENT "jet_bench: extracting CGAL sample meshes from ${JET_BENCH_TARBALL}"
    VERBATIM)
  add_custom_target(jet_bench_data DEPENDS ${mesh_files})
else()
  message(STATUS "jet_bench: CGAL's data.tar.gz not found (libcgal-demo); only the Bezier mesh will be measured")
  add_custom_target(jet_bench_data)
endif()

add_executable(jet_bench jet_bench.cpp)
# Eigen's AVX-512 reductions trip a false -Wmaybe-uninitialized in GCC 12.
target_compile_options(jet_bench PRIVATE -Wno-maybe-uninitialized)
add_dependencies(jet_bench jet_bench_data)
target_link_libraries(jet_bench PRIVATE jetridge CGAL::CGAL nlohmann_json::nlohmann_json)
list(JOIN JET_BENCH_MESHES "," mesh_list)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
list(JOIN JETRIDGE_OPT_FLAGS " " opt_flags)
target_compile_definitions(jet_bench PRIVATE CGAL_EIGEN3_ENABLED
  JET_BENCH_DATA_DIR="${JET_BENCH_DATA}" JET_BENCH_MESHES="${mesh_list}"
  JET_BENCH_FLAGS="${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}} ${opt_flags}")

# ridge_bench: jetridge's and CGAL's whole ridge pipelines (read, degree-4 jets, ridges,
# umbilics, write) side by side, each run in its own process; plus a scaling series.
#   cmake --build build --target ridge_bench && build/bench/ridge_bench
# It reuses jet_bench's meshes (armadillo, bunny00) and adds fandisk from the same tarball.
set(RIDGE_BENCH_MESHES armadillo bunny00 fandisk)
if(JET_BENCH_TARBALL AND EXISTS ${JET_BENCH_TARBALL})
  add_custom_command(OUTPUT ${JET_BENCH_DATA}/fandisk.off
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}
    COMMAND tar -xzf ${JET_BENCH_TARBALL} -C ${CMAKE_CURRENT_BINARY_DIR} data/meshes/fandisk.off
    COMMAND ${CMAKE_COMMAND} -E touch ${JET_BENCH_DATA}/fandisk.off
    DEPENDS ${JET_BENCH_TARBALL}
    COMMENT "ridge_bench: extracting fandisk.off from ${JET_BENCH_TARBALL}"
    VERBATIM)
  add_custom_target(ridge_bench_data DEPENDS ${JET_BENCH_DATA}/fandisk.off)
  add_dependencies(ridge_bench_data jet_bench_data)
else()
  add_custom_target(ridge_bench_data)
endif()
add_executable(ridge_bench ridge_bench.cpp)
target_compile_options(ridge_bench PRIVATE -Wno-maybe-uninitialized)
add_dependencies(ridge_bench ridge_bench_data)
target_link_libraries(ridge_bench PRIVATE jetridge CGAL::CGAL nlohmann_json::nlohmann_json)
list(JOIN RIDGE_BENCH_MESHES "," ridge_mesh_list)
target_compile_definitions(ridge_bench PRIVATE CGAL_EIGEN3_ENABLED
  RIDGE_BENCH_DATA_DIR="${JET_BENCH_DATA}" RIDGE_BENCH_MESHES="${ridge_mesh_list}"
  RIDGE_BENCH_FLAGS="${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}} ${opt_flags}")

# noise_sweep: ridges and umbilics of noisy and irregular meshes of the ellipsoid, the Bezier patch and
# the blend against the exact ones, jetridge's CLI (each --config) and CGAL's Ridges_3 side by side.
#   cmake --build build --target noise_sweep jetridge_cli && build/bench/noise_sweep --json sweep.json
add_executable(noise_sweep noise_sweep.cpp)
target_compile_options(noise_sweep PRIVATE -Wno-maybe-uninitialized)
add_dependencies(noise_sweep jetridge_cli)
target_link_libraries(noise_sweep PRIVATE jetridge CGAL::CGAL nlohmann_json::nlohmann_json)
target_compile_definitions(noise_sweep PRIVATE CGAL_EIGEN3_ENABLED NOISE_SWEEP_CLI="$<TARGET_FILE:jetridge_cli>"
  NOISE_SWEEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# topology_bench: jetridge's certified topology of a ridge curve (study points + graph, §7.7)
# against CGAL's Curve_analysis_2 of the same P (needs MPFI, like the test-only cross-check).
#   cmake --build build --target topology_bench && build/bench/topology_bench --json topo.json
find_library(MPFI_LIBRARY mpfi)
find_path(MPFI_INCLUDE_DIR mpfi.h)
if(MPFI_LIBRARY AND MPFI_INCLUDE_DIR)
  add_executable(topology_bench topology_bench.cpp)
  target_include_directories(topology_bench PRIVATE ${MPFI_INCLUDE_DIR} ${CMAKE_SOURCE_DIR}/tests/topology_cgal)
  target_link_libraries(topology_bench PRIVATE jetridge CGAL::CGAL ${MPFI_LIBRARY} nlohmann_json::nlohmann_json)
  target_compile_definitions(topology_bench PRIVATE CGAL_USE_MPFI TOPOLOGY_BENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# cloud_bench: the point-cloud ridge pipeline (jets on the points, advancing-front surface,
# ch. 5) against the mesh pipeline on the grid of the same Bézier surface, stage by stage.
#   cmake --build build --target cloud_bench && build/bench/cloud_bench --points 1000000
#   build/bench/cloud_bench --sweep bezier --points 50000 --seeds 20   # umbilics found, sample by sample
add_executable(cloud_bench cloud_bench.cpp)
target_include_directories(cloud_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(cloud_bench PRIVATE jetridge nlohmann_json::nlohmann_json)
