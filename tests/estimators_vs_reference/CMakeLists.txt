# The estimators and the fit on reference-simulator data with a known model error.
add_executable(windbob_estimators_vs_reference_test estimators_vs_reference_test.cc)
target_link_libraries(windbob_estimators_vs_reference_test PRIVATE windbob_estimate_testing
  windbob_fit windbob_diagnose windbob_datasets GTest::gtest_main)
gtest_discover_tests(windbob_estimators_vs_reference_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS accuracy)
