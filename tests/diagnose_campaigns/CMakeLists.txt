# The hidden-effect verdicts: synthetic video campaigns, each with one hidden
# effect in a steady wind, through the whole pipeline (windbob-synth → windbob
# run → windbob-diagnose), checked against the generator's truth. Label
# 'accuracy'; the full suite is also 'slow' (scripts/bench.sh runs it), CI runs
# the small share below.
add_executable(windbob_diagnose_campaign_test diagnose_campaign_test.cc)
target_link_libraries(windbob_diagnose_campaign_test PRIVATE windbob_store nlohmann_json::nlohmann_json
                      GTest::gtest_main)
add_dependencies(windbob_diagnose_campaign_test windbob windbob-synth windbob-diagnose)
target_compile_definitions(windbob_diagnose_campaign_test PRIVATE
  WINDBOB_BIN_DIR="${WINDBOB_STAGE_BIN_DIR}")
gtest_discover_tests(windbob_diagnose_campaign_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "slow;accuracy" TIMEOUT 3600)

# CI's share: the same test from quarter-scale video, 30 s runs, the null case
# and two effects.
add_executable(windbob_diagnose_campaign_ci_test diagnose_campaign_test.cc)
target_link_libraries(windbob_diagnose_campaign_ci_test PRIVATE windbob_store nlohmann_json::nlohmann_json
                      GTest::gtest_main)
add_dependencies(windbob_diagnose_campaign_ci_test windbob windbob-synth windbob-diagnose)
target_compile_definitions(windbob_diagnose_campaign_ci_test PRIVATE
  WINDBOB_BIN_DIR="${WINDBOB_STAGE_BIN_DIR}" WINDBOB_DIAGNOSE_CI=1)
gtest_discover_tests(windbob_diagnose_campaign_ci_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS accuracy TIMEOUT 600)
