add_library(windbob_init video_survey.cc init_campaign.cc)
target_include_directories(windbob_init PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_init PUBLIC windbob_video windbob_anemometer windbob_config
                      windbob_core opencv_core opencv_imgproc)

# windbob_datasets: the generator makes the small videos and logs init reads.
add_executable(windbob_init_test init_test.cc)
target_link_libraries(windbob_init_test PRIVATE windbob_init windbob_datasets GTest::gtest_main)
gtest_discover_tests(windbob_init_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
