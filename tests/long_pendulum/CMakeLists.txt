# The pivot above the frame: windbob-synth's long_pendulum profile (a 50 g,
# 65 mm bob on 1.7 m swinging ±10°) through `windbob run --until kinematics`
# with no pivot in the manifest; the pivot, θ and its period against the truth.
if(TARGET windbob_datasets AND TARGET windbob_vision)
  add_executable(windbob_long_pendulum_test long_pendulum_test.cc)
  target_link_libraries(windbob_long_pendulum_test PRIVATE windbob_datasets windbob_store
    GTest::gtest_main)
  target_compile_definitions(windbob_long_pendulum_test PRIVATE WINDBOB_BIN="$<TARGET_FILE:windbob>")
  add_dependencies(windbob_long_pendulum_test windbob)
  gtest_discover_tests(windbob_long_pendulum_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
