# The campaign driver (`windbob run`): its own library, as it links every stage.
add_library(windbob_campaign_driver driver.cc driver_progress.cc driver_stages.cc
  results_table.cc)
target_include_directories(windbob_campaign_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_campaign_driver PUBLIC windbob_config windbob_store spdlog::spdlog
  PRIVATE windbob_video windbob_kinematics windbob_fit windbob_diagnose windbob_estimate_stages windbob_summary windbob_reports
  Threads::Threads)
# The tracker joins the table as soon as its library exists (evaluated at
# generate time, so the order in which folders are added does not matter).
target_link_libraries(windbob_campaign_driver PRIVATE
  $<$<TARGET_EXISTS:windbob_vision>:windbob_vision>)
target_compile_definitions(windbob_campaign_driver PRIVATE
  WINDBOB_HAVE_VISION=$<TARGET_EXISTS:windbob_vision>)

add_executable(windbob_campaign_driver_test driver_test.cc)
target_link_libraries(windbob_campaign_driver_test PRIVATE windbob_campaign_driver
  windbob_video_testing SQLite::SQLite3 GTest::gtest_main)
target_compile_definitions(windbob_campaign_driver_test PRIVATE WINDBOB_BIN="$<TARGET_FILE:windbob>")
add_dependencies(windbob_campaign_driver_test windbob)
gtest_discover_tests(windbob_campaign_driver_test DISCOVERY_TIMEOUT 60)
