find_package(GTest REQUIRED)
include(GoogleTest)
# One test program per layer folder; a new test file in a folder joins its program.
foreach(layer mesh jets io surfaces study ridges polysurf render cli)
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
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
