# tests/serve/browser: the browser test of `twodof tune` -- Debian's headless Chromium driven by
# the DevTools protocol over a pipe.  One ctest test for the whole program, so that one browser
# serves all of its cases (starting Chromium is most of its time).
add_executable(test_serve_browser ${CMAKE_CURRENT_SOURCE_DIR}/browser/test_tune_browser.cpp)
target_link_libraries(test_serve_browser PRIVATE twodof_cli_lib GTest::gtest_main)
target_include_directories(test_serve_browser PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_options(test_serve_browser PRIVATE ${TWODOF_TEST_COMPILE_OPTIONS})
target_compile_definitions(test_serve_browser PRIVATE
  TWODOF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TWODOF_BINARY_DIR="${CMAKE_BINARY_DIR}"
  TWODOF_CLI="$<TARGET_FILE:twodof_cli>")
add_dependencies(test_serve_browser twodof_cli)
add_test(NAME serve_browser COMMAND test_serve_browser)
set_tests_properties(serve_browser PROPERTIES TIMEOUT 600)
