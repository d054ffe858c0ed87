add_library(windbob_kinematics
  still_start.cc
  circle_fit.cc
  camera_geometry.cc
  perspective.cc
  run_kinematics.cc
  kinematics_stage.cc)
target_include_directories(windbob_kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_kinematics PUBLIC windbob_signal windbob_store windbob_campaign
                      Eigen3::Eigen Ceres::ceres)

add_executable(windbob_kinematics_test kinematics_test.cc kinematics_stage_test.cc perspective_test.cc)
# windbob_datasets: its pinhole camera is the independent projection the solve is checked against.
target_link_libraries(windbob_kinematics_test PRIVATE windbob_kinematics windbob_model windbob_datasets
                      GTest::gtest_main)
gtest_discover_tests(windbob_kinematics_test DISCOVERY_TIMEOUT 60)

# End to end with the generator and the tracker: the ball out of the camera's
# plane at quarter scale (a few seconds to generate and run). Deferred to the end
# of configuration: datasets/ and pipeline/vision/ are added after this folder.
function(windbob_kinematics_video_test)
  if(TARGET windbob_datasets AND TARGET windbob_vision)
    add_executable(windbob_kinematics_video_test
      ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/kinematics_video_test.cc)
    target_link_libraries(windbob_kinematics_video_test PRIVATE windbob_kinematics
      windbob_campaign_driver windbob_datasets windbob_store GTest::gtest_main)
    gtest_discover_tests(windbob_kinematics_video_test DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL windbob_kinematics_video_test)
