# The report: figures through gnuplot, CSV exports, index.html .
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER report_sources EXCLUDE REGEX "(_test|main|test_store)\\.cc$")
add_library(windbob_reports ${report_sources})
target_include_directories(windbob_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_reports PUBLIC windbob_store windbob_model windbob_estimate windbob_summary windbob_fit windbob_config
                      windbob_core fmt::fmt)


file(GLOB report_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(windbob_reports_test ${report_tests} test_store.cc)
target_link_libraries(windbob_reports_test PRIVATE windbob_reports windbob_fit
                      windbob_estimate_stages windbob_summary GTest::gtest_main)
target_compile_definitions(windbob_reports_test PRIVATE
  WINDBOB_REPORT_BIN="$<TARGET_FILE:windbob-report>")
add_dependencies(windbob_reports_test windbob-report)
gtest_discover_tests(windbob_reports_test DISCOVERY_TIMEOUT 60)

add_executable(windbob_reports_test_store test_store_main.cc test_store.cc)
target_link_libraries(windbob_reports_test_store PRIVATE windbob_reports windbob_fit
                      windbob_estimate_stages windbob_summary)
