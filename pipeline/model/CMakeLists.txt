add_library(windbob_model
  simulator.cc
  derived.cc
  scenario.cc
  params_json.cc)
target_include_directories(windbob_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_model PUBLIC windbob_core Eigen3::Eigen)

add_executable(windbob_model_test
  pendulum_test.cc
  simulator_test.cc
  derived_test.cc
  scenario_test.cc)
target_link_libraries(windbob_model_test PRIVATE windbob_model Ceres::ceres GTest::gtest_main)
gtest_discover_tests(windbob_model_test DISCOVERY_TIMEOUT 60)

add_executable(model_bench model_bench.cc)
target_link_libraries(model_bench PRIVATE windbob_model benchmark::benchmark)
