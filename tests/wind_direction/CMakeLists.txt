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
  # One ctest entry per case; the 1080p ones are the bench (label slow). The
  # lens cases film through a webcam's lens, calibrated from a rendered
  # chessboard by `windbob calibrate`, and run with the lens handled and ignored.
  foreach(case small:SmallCampaign:600 1080p:FullScale:3600
               lens_small:SmallCampaignThroughLens:900 lens_1080p:FullScaleThroughLens:5400)
    string(REPLACE ":" ";" parts ${case})
    list(GET parts 0 name)
    list(GET parts 1 filter)
    list(GET parts 2 timeout)
    add_test(NAME windbob_wind_direction_${name}
      COMMAND windbob_wind_direction_test --gtest_filter=WindDirection.${filter})
    set_tests_properties(windbob_wind_direction_${name} PROPERTIES TIMEOUT ${timeout})
    if(name MATCHES "1080p")
      set_tests_properties(windbob_wind_direction_${name} PROPERTIES LABELS "slow;accuracy")
    endif()
  endforeach()
endif()
