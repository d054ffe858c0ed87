add_library(windbob_kinematics
  still_start.cc
  circle_fit.cc
  pivot_fit.cc
  camera_geometry.cc
  camera_shift.cc
  perspective.cc
  camera_pose.cc
  lens_undistortion.cc
  run_kinematics.cc
  kinematics_stage.cc)
target_include_directories(windbob_kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_kinematics PUBLIC windbob_signal windbob_store windbob_config
                      Eigen3::Eigen Ceres::ceres PRIVATE opencv_core opencv_calib3d spdlog::spdlog)

add_executable(windbob_kinematics_test kinematics_test.cc kinematics_stage_test.cc perspective_test.cc
               pivot_fit_test.cc camera_pose_test.cc
               perspective_stage_test.cc)
# windbob_datasets: its pinhole camera is the independent projection the solve is
# checked against, its physics and manifest the out-of-plane campaign.
target_link_libraries(windbob_kinematics_test PRIVATE windbob_kinematics windbob_model windbob_datasets
                      GTest::gtest_main)
gtest_discover_tests(windbob_kinematics_test DISCOVERY_TIMEOUT 60)

# Through a lens: windbob-calibrate on the synthetic board gives the calibration.
add_executable(windbob_kinematics_lens_test lens_stage_test.cc)
target_link_libraries(windbob_kinematics_lens_test PRIVATE windbob_kinematics windbob_calibrate windbob_datasets
                      GTest::gtest_main)
gtest_discover_tests(windbob_kinematics_lens_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

