add_library(windbob_fit
  fit_parameters.cc
  fit_stage.cc
  fit_window.cc
  trajectory_fit.cc
  jackknife.cc)
target_include_directories(windbob_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_fit PUBLIC windbob_model windbob_store windbob_config Ceres::ceres Eigen3::Eigen
  PRIVATE fmt::fmt)

add_executable(windbob_fit_test
  fit_stage_test.cc
  fit_window_test.cc
  trajectory_fit_test.cc
  jackknife_test.cc)
target_link_libraries(windbob_fit_test PRIVATE windbob_fit windbob_estimate_testing GTest::gtest_main)
gtest_discover_tests(windbob_fit_test DISCOVERY_TIMEOUT 60)
