# The registry of physical effects, checked effect by effect: the generic
# checks every registered effect must pass (registry_test.cc), and one file of
# its own per effect that needs more (<effect>_test.cc, picked up here).
file(GLOB effect_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(windbob_effects_test ${effect_tests})
target_link_libraries(windbob_effects_test PRIVATE windbob_model windbob_fit windbob_diagnose
                      windbob_datasets windbob_reference Ceres::ceres GTest::gtest_main)
gtest_discover_tests(windbob_effects_test DISCOVERY_TIMEOUT 60)
