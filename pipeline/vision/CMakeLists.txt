add_library(windbob_vision colour.cc blobs.cc background.cc acquisition.cc luma_outline.cc coverage_centre.cc weighted_centre.cc tracker.cc calibration.cc temporal_median.cc run_sample.cc motion_search.cc
            track_stage.cc)
target_include_directories(windbob_vision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_vision PUBLIC windbob_video windbob_store windbob_config windbob_core opencv_core opencv_imgproc spdlog::spdlog)

add_executable(windbob_vision_test tracker_test.cc track_stage_test.cc temporal_median_test.cc)
target_link_libraries(windbob_vision_test PRIVATE windbob_vision windbob_video_testing GTest::gtest_main)
gtest_discover_tests(windbob_vision_test DISCOVERY_TIMEOUT 60)

add_executable(windbob_video_bench video_bench.cc)
target_link_libraries(windbob_video_bench PRIVATE windbob_vision windbob_video_testing)
