# The student simulator page (scripts/web.sh compiles the model with emcc) and
# its test in headless Chromium. Nothing else in the build uses it.
find_program(WINDBOB_EMCC emcc)
if(WINDBOB_EMCC)
  # `cmake --build build --target web` builds build/web/index.html.
  add_custom_target(web
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/web.sh ${CMAKE_BINARY_DIR}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Building the simulator page ${CMAKE_BINARY_DIR}/web/index.html"
    USES_TERMINAL)
endif()

# The fixture builds the page first, so scripts/test.sh (ctest) tests the page
# of these sources (from scratch 5-14 min of emcc on a busy two-core machine;
# after that only what changed is compiled). Both skip (exit 77) only with
# WINDBOB_NO_WEB=1; a missing emcc or chromium fails and says what to install.
add_test(NAME windbob_web_page_build
         COMMAND ${PROJECT_SOURCE_DIR}/web/test/build_page.sh ${CMAKE_BINARY_DIR})
set_tests_properties(windbob_web_page_build PROPERTIES
  FIXTURES_SETUP windbob_web_page SKIP_RETURN_CODE 77 TIMEOUT 1800 LABELS web)
add_test(NAME windbob_web
         COMMAND ${PROJECT_SOURCE_DIR}/web/test/web_test.sh ${CMAKE_BINARY_DIR}
                 $<TARGET_FILE:windbob-simulate>)
set_tests_properties(windbob_web PROPERTIES
  FIXTURES_REQUIRED windbob_web_page SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS web)

# The page's CSV reader in node (node comes with emscripten).
add_test(NAME windbob_web_csv
         COMMAND bash -c "if [[ \"\${WINDBOB_NO_WEB:-0}\" == 1 ]]; then exit 77; fi; exec node '${PROJECT_SOURCE_DIR}/web/test/csv_test.js'")
set_tests_properties(windbob_web_csv PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS web)

# The bindings' own algorithms, natively, against a second method.
add_executable(windbob_web_bindings_test
  test/bindings_test.cc
  bindings/window_dynamic.cc
  bindings/spherical_rk4.cc
  bindings/free_swing_cd_fit.cc)
target_include_directories(windbob_web_bindings_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_web_bindings_test PRIVATE windbob_estimate windbob_estimate_testing
                      windbob_model GTest::gtest_main)
gtest_discover_tests(windbob_web_bindings_test DISCOVERY_TIMEOUT 60)
