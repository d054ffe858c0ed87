add_library(windbob_signal butterworth.cc iir_filter.cc derivatives.cc noise_floor.cc)
target_include_directories(windbob_signal PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(windbob_signal_test butterworth_test.cc derivatives_test.cc noise_floor_test.cc)
target_link_libraries(windbob_signal_test PRIVATE windbob_signal GTest::gtest_main)
gtest_discover_tests(windbob_signal_test DISCOVERY_TIMEOUT 60)
