# The report at the end of the whole pipeline (here, above the driver, which it
# runs): a small synthetic campaign (seven quarter-scale videos rendered,
# decoded and tracked) through `windbob run`, then the report.
add_executable(windbob_reports_campaign_test campaign_report_test.cc)
target_link_libraries(windbob_reports_campaign_test PRIVATE windbob_reports windbob_campaign_driver
                      GTest::gtest_main)
target_compile_definitions(windbob_reports_campaign_test PRIVATE
  WINDBOB_SYNTH_BIN="$<TARGET_FILE:windbob-synth>"
  WINDBOB_BIN="$<TARGET_FILE:windbob>")
add_dependencies(windbob_reports_campaign_test windbob-synth windbob)
gtest_discover_tests(windbob_reports_campaign_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
