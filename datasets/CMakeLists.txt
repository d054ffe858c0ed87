# The encoder on its own: the decoder's tests make their clips with it too.
add_library(windbob_video_encoder video_encoder.cc)
target_include_directories(windbob_video_encoder PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_video_encoder PUBLIC opencv_core PRIVATE PkgConfig::FFMPEG)

add_library(windbob_datasets
  effects.cc
  campaign_spec.cc
  look.cc
  camera.cc
  lens_distortion.cc
  calibration_board.cc
  blower_wind.cc
  scene.cc
  frame_renderer.cc
  anemometer_log.cc
  generate.cc
  profiles.cc
  reference_physics.cc)
target_include_directories(windbob_datasets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_datasets
  PUBLIC windbob_video_encoder windbob_model windbob_reference windbob_config windbob_core opencv_core opencv_imgproc Eigen3::Eigen
  PRIVATE PkgConfig::FFMPEG Threads::Threads fmt::fmt)


add_executable(windbob_datasets_test synth_test.cc)
target_link_libraries(windbob_datasets_test PRIVATE windbob_datasets opencv_videoio GTest::gtest_main)
gtest_discover_tests(windbob_datasets_test DISCOVERY_TIMEOUT 60)

add_executable(windbob_lens_test lens_test.cc)
target_link_libraries(windbob_lens_test PRIVATE windbob_datasets opencv_calib3d GTest::gtest_main)
gtest_discover_tests(windbob_lens_test DISCOVERY_TIMEOUT 60)

add_executable(synth_bench synth_bench.cc)
target_link_libraries(synth_bench PRIVATE windbob_datasets benchmark::benchmark)
