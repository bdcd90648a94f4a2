find_package(GTest REQUIRED)
include(GoogleTest)
# One test program per layer folder; a new test file in a folder joins its program.
foreach(layer mesh jets io surfaces study ridges polysurf topology render cli reconstruct)
  file(GLOB layer_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(layer_tests)
    add_executable(test_${layer} ${layer_tests})
    target_include_directories(test_${layer} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(test_${layer} PRIVATE jetridge GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
    target_compile_definitions(test_${layer} PRIVATE
      JETRIDGE_CLI="$<TARGET_FILE:jetridge_cli>"
      JETRIDGE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
      JETRIDGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    add_dependencies(test_${layer} jetridge_cli)
    # 1800 s: the (4,4) patch's Table 7.1 and Fig. 7.4 tests take about 5 minutes each on one core.
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800)
  endif()
endforeach()

# CGAL's certified curve analysis (Algebraic_kernel_d_2) as the reference for the topology graph:
# test-only, its own program so that CGAL's flags (-frounding-math) stay there; GMP, MPFR and
# MPFI (Debian: libcgal-dev, libmpfi-dev). Without them the cross-check is not built.
find_package(CGAL QUIET)
find_library(MPFI_LIBRARY mpfi)
find_path(MPFI_INCLUDE_DIR mpfi.h)
if(CGAL_FOUND AND MPFI_LIBRARY AND MPFI_INCLUDE_DIR)
  add_executable(test_topology_cgal topology_cgal/test_cgal_cross_check.cpp)
  target_include_directories(test_topology_cgal PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR} ${MPFI_INCLUDE_DIR})
  target_link_libraries(test_topology_cgal PRIVATE jetridge CGAL::CGAL ${MPFI_LIBRARY} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_topology_cgal PRIVATE CGAL_USE_MPFI JETRIDGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(test_topology_cgal DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
else()
  message(WARNING "CGAL or MPFI not found: the topology cross-check against CGAL is not built")
endif()

# The HTML viewer in a headless browser (tests/viewer/).
add_subdirectory(viewer)

# The bad-input catalogue of the CLI (tests/robustness/).
add_subdirectory(robustness)
