add_library(windbob_estimate
  angle_history.cc
  still_noise.cc
  planar_partials.cc
  equilibrium_estimator.cc
  dynamic_estimator.cc
  ekf.cc
  rts_smoother.cc
  window_summary.cc
  settled_window.cc
  calibration_line.cc
  position_history.cc
  equilibrium_3d.cc
  ekf_3d.cc
  rts_3d.cc)
target_include_directories(windbob_estimate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_estimate PUBLIC windbob_model windbob_signal Eigen3::Eigen PRIVATE Ceres::ceres fmt::fmt)

# The estimate stage over the store (windbob-estimate).
add_library(windbob_estimate_stages estimate_stage.cc)
target_link_libraries(windbob_estimate_stages PUBLIC windbob_estimate windbob_store
                      nlohmann_json::nlohmann_json PRIVATE windbob_config windbob_core fmt::fmt)

# Simulated angle histories with known truth, for tests and the benchmark.
add_library(windbob_estimate_testing simulated_history.cc)
target_link_libraries(windbob_estimate_testing PUBLIC windbob_estimate windbob_model windbob_reference)

add_executable(windbob_estimate_test
  planar_partials_test.cc
  equilibrium_estimator_test.cc
  dynamic_estimator_test.cc
  ekf_test.cc
  window_summary_test.cc
  settled_window_test.cc
  wind_3d_test.cc)
target_link_libraries(windbob_estimate_test PRIVATE windbob_estimate windbob_estimate_testing windbob_kinematics
                      windbob_store windbob_model windbob_signal Ceres::ceres GTest::gtest_main)
gtest_discover_tests(windbob_estimate_test DISCOVERY_TIMEOUT 60)

add_executable(estimate_bench estimate_bench.cc)
target_link_libraries(estimate_bench PRIVATE windbob_estimate windbob_estimate_testing
                      benchmark::benchmark)
