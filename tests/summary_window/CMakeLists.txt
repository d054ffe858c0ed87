# Summary windows from video: a quarter-scale campaign of short runs through
# `windbob run`; no window reaches back into the still start or the ramp, and
# each row's coverage is stored and printed.
if(TARGET windbob_datasets AND TARGET windbob_vision)
  add_executable(windbob_summary_window_test summary_window_test.cc)
  target_link_libraries(windbob_summary_window_test PRIVATE windbob_datasets windbob_store
    GTest::gtest_main)
  target_compile_definitions(windbob_summary_window_test PRIVATE WINDBOB_BIN="$<TARGET_FILE:windbob>")
  add_dependencies(windbob_summary_window_test windbob)
  gtest_discover_tests(windbob_summary_window_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
