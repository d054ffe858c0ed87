find_package(Boost 1.71 REQUIRED)

add_library(windbob_reference
  reference_pendulum.cc
  forces.cc
  drag_law.cc
  wind_profile.cc)
target_include_directories(windbob_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_reference PUBLIC Eigen3::Eigen Boost::headers)

add_executable(windbob_reference_test reference_test.cc)
target_link_libraries(windbob_reference_test PRIVATE windbob_reference GTest::gtest_main)
gtest_discover_tests(windbob_reference_test DISCOVERY_TIMEOUT 60)

add_executable(reference_bench reference_bench.cc)
target_link_libraries(reference_bench PRIVATE windbob_reference benchmark::benchmark)
