# What a campaign is made of, as its manifest says: the bottom of the pipeline
# beside the model, read by every stage that needs the apparatus or camera.
add_library(windbob_config manifest.cc apparatus.cc calibration_file.cc)
target_include_directories(windbob_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_config PUBLIC windbob_core windbob_model PRIVATE opencv_core fmt::fmt)

add_executable(windbob_config_test manifest_test.cc calibration_file_test.cc)
target_link_libraries(windbob_config_test PRIVATE windbob_config opencv_core GTest::gtest_main)
target_compile_definitions(windbob_config_test PRIVATE WINDBOB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(windbob_config_test DISCOVERY_TIMEOUT 60)
