add_library(windbob_diagnose
  ending.cc
  outside_plane.cc
  candidates.cc
  diagnose.cc
  diagnose_stage.cc
  disagreement.cc
  turbulence.cc)
target_include_directories(windbob_diagnose PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_diagnose PUBLIC windbob_fit windbob_config windbob_signal PRIVATE spdlog::spdlog)

add_executable(windbob_diagnose_test
  candidates_test.cc
  diagnose_stage_test.cc
  diagnose_decision_test.cc
  diagnose_test.cc
  turbulence_test.cc)
target_link_libraries(windbob_diagnose_test PRIVATE windbob_diagnose windbob_datasets GTest::gtest_main)
gtest_discover_tests(windbob_diagnose_test DISCOVERY_TIMEOUT 60)
