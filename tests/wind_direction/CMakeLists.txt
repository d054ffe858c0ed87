# The wind in three dimensions from video: windbob-synth campaigns with the
# wind yawed 0°, 20° and 45° out of the camera's plane, filmed by a camera
# tilted 10°, through `windbob run`, with a square lens and through a webcam's
# distorting one. CI (…SmallCampaign…): 640×360, 16 s runs, stated loose
# tolerances. Bench (label slow, …FullScale…): 1080p, 30 s runs, the 3° / 2 %
# target.
if(TARGET windbob_datasets AND TARGET windbob_vision)
  add_executable(windbob_wind_direction_test wind_direction_test.cc)
  target_link_libraries(windbob_wind_direction_test PRIVATE windbob_datasets windbob_store
    windbob_config GTest::gtest_main)
  target_compile_definitions(windbob_wind_direction_test PRIVATE WINDBOB_BIN="$<TARGET_FILE:windbob>")
  add_dependencies(windbob_wind_direction_test windbob)
  add_test(NAME windbob_wind_direction_small
    COMMAND windbob_wind_direction_test --gtest_filter=WindDirection.SmallCampaign)
  set_tests_properties(windbob_wind_direction_small PROPERTIES TIMEOUT 600)
  add_test(NAME windbob_wind_direction_1080p
    COMMAND windbob_wind_direction_test --gtest_filter=WindDirection.FullScale)
  set_tests_properties(windbob_wind_direction_1080p PROPERTIES LABELS "slow;accuracy" TIMEOUT 3600)
  # The same through a webcam's lens, calibrated from a rendered chessboard by
  # `windbob calibrate`; run with the lens handled and with it ignored.
  add_test(NAME windbob_wind_direction_lens_small
    COMMAND windbob_wind_direction_test --gtest_filter=WindDirection.SmallCampaignThroughLens)
  set_tests_properties(windbob_wind_direction_lens_small PROPERTIES TIMEOUT 900)
  add_test(NAME windbob_wind_direction_lens_1080p
    COMMAND windbob_wind_direction_test --gtest_filter=WindDirection.FullScaleThroughLens)
  set_tests_properties(windbob_wind_direction_lens_1080p PROPERTIES LABELS "slow;accuracy" TIMEOUT 5400)
endif()
