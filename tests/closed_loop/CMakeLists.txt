# The loop closed: a campaign built like the paper's Fig. 14 (the ball leaves a
# Gaussian jet's core as it deflects, the anemometer is held at the rest
# position) through `windbob run --diagnose`; the estimates with the diagnosed
# model must meet the true wind and the anemometer within their uncertainty.
# Half-scale video (960×540), about three minutes on this machine: at quarter
# scale the tracker's own bias on a 6.5 px ball moves the fitted jet 3 % (5σ
# of its fit), which no uncertainty windbob states yet covers. Label 'accuracy'.
add_executable(windbob_closed_loop_test closed_loop_test.cc)
target_link_libraries(windbob_closed_loop_test PRIVATE windbob_store windbob_summary
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(windbob_closed_loop_test windbob windbob-synth)
target_compile_definitions(windbob_closed_loop_test PRIVATE WINDBOB_BIN_DIR="${WINDBOB_STAGE_BIN_DIR}")
gtest_discover_tests(windbob_closed_loop_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS accuracy TIMEOUT 900)
