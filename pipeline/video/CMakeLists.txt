add_library(windbob_video
  image_sequence.cc
  libav_util.cc
  timeline.cc
  libav_source.cc
  opencv_source.cc
  decode_stage.cc)
target_include_directories(windbob_video PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_video PUBLIC windbob_store windbob_core
  opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio PkgConfig::FFMPEG spdlog::spdlog)

add_library(windbob_video_testing test_clip.cc)
target_include_directories(windbob_video_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_video_testing PUBLIC windbob_video_encoder opencv_core opencv_imgproc opencv_imgcodecs GTest::gtest
  PRIVATE fmt::fmt)

add_executable(windbob_video_test timeline_test.cc frame_source_test.cc decode_stage_test.cc formats_test.cc)
target_link_libraries(windbob_video_test PRIVATE windbob_video windbob_video_testing GTest::gtest_main)
gtest_discover_tests(windbob_video_test DISCOVERY_TIMEOUT 60)
