# What the campaign's estimates add up to: windbob-summarize (per-run window
# summaries with their uncertainty, the calibration lines), the estimates again
# with the diagnosed model, and the gap to the anemometer. Above fit: the
# uncertainty carries the fitted parameters' covariance and a leave-one-run-out
# refit into the wind.
add_library(windbob_summary summarize_stage.cc reestimate_stage.cc anemometer_gap.cc
            model_uncertainty.cc uncertainty_budget.cc direction_table.cc
            quality.cc)
target_include_directories(windbob_summary PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_summary PUBLIC windbob_estimate_stages windbob_estimate windbob_store
                      nlohmann_json::nlohmann_json
                      PRIVATE windbob_fit windbob_anemometer windbob_config windbob_core fmt::fmt)

add_executable(windbob_summary_test stages_test.cc model_uncertainty_test.cc anemometer_gap_test.cc
               uncertainty_budget_test.cc)
target_link_libraries(windbob_summary_test PRIVATE windbob_summary windbob_estimate_testing
                      windbob_fit windbob_store windbob_model GTest::gtest_main)
gtest_discover_tests(windbob_summary_test DISCOVERY_TIMEOUT 60)
