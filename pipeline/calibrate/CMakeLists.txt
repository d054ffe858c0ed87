# The camera's calibration from a board video or image folder (windbob-calibrate).
add_library(windbob_calibrate board_corners.cc board_frames.cc camera_calibration.cc run_calibrate.cc)
target_include_directories(windbob_calibrate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_calibrate PUBLIC windbob_config windbob_video windbob_store windbob_core
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d nlohmann_json::nlohmann_json)

add_executable(windbob_calibrate_test calibrate_test.cc)
target_link_libraries(windbob_calibrate_test PRIVATE windbob_calibrate windbob_datasets GTest::gtest_main)
gtest_discover_tests(windbob_calibrate_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
