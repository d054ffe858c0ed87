# The whole pipeline from video, as a user runs it: windbob-synth's small steady
# campaign through `windbob run`, its printed per-throttle table and stored fit
# and summaries checked against the generator's truth.
if(TARGET windbob_datasets AND TARGET windbob_vision)
  add_executable(windbob_end_to_end_test campaign_end_to_end_test.cc)
  target_link_libraries(windbob_end_to_end_test PRIVATE windbob_datasets windbob_store
    GTest::gtest_main)
  target_compile_definitions(windbob_end_to_end_test PRIVATE WINDBOB_BIN="$<TARGET_FILE:windbob>")
  add_dependencies(windbob_end_to_end_test windbob)
  gtest_discover_tests(windbob_end_to_end_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()
