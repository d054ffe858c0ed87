# A video damaged in its summary window, end to end through `windbob run`: the
# frames libavcodec reports damaged are stored 'corrupt' (no ball, no angle),
# counted in the track log and the summary, and the row that rests on them is
# marked and fails the run; the undamaged runs stay unmarked.
if(TARGET windbob_datasets AND TARGET windbob_vision)
  add_executable(windbob_damaged_video_test damaged_video_test.cc)
  target_link_libraries(windbob_damaged_video_test PRIVATE windbob_datasets windbob_store
    windbob_video GTest::gtest_main)
  target_compile_definitions(windbob_damaged_video_test PRIVATE WINDBOB_BIN="$<TARGET_FILE:windbob>")
  add_dependencies(windbob_damaged_video_test windbob)
  gtest_discover_tests(windbob_damaged_video_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
