# The viewer in headless Chromium (Selenium + chromedriver, Debian: chromium, chromium-driver,
# python3-selenium, python3-pil); skipped (exit 77) when they are missing.
add_test(NAME viewer_browser COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer.py --cli $<TARGET_FILE:jetridge_cli>)
set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
find_package(ZLIB REQUIRED)
target_link_libraries(test_render PRIVATE ZLIB::ZLIB)  # the viewer page test inflates its arrays
