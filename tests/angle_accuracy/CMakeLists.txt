# Video → angles accuracy against synthetic truth: a library for the end-to-end
# test and a tool for scripts/bench.sh.
add_library(windbob_angle_accuracy angle_accuracy.cc pixel_accuracy.cc)
target_include_directories(windbob_angle_accuracy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_angle_accuracy PUBLIC windbob_store windbob_core)
add_executable(windbob_angle_accuracy_tool main.cc)
set_target_properties(windbob_angle_accuracy_tool PROPERTIES OUTPUT_NAME windbob_angle_accuracy)
target_link_libraries(windbob_angle_accuracy_tool PRIVATE windbob_angle_accuracy)

# The end-to-end test needs the generator and the tracker (tests/ is added after
# pipeline/ and datasets/, so their targets are known here).
if(TARGET windbob_datasets AND TARGET windbob_vision)
  add_executable(windbob_video_to_angles_test video_to_angles_test.cc)
  target_link_libraries(windbob_video_to_angles_test PRIVATE windbob_angle_accuracy
    windbob_campaign_driver windbob_datasets windbob_vision GTest::gtest_main)
  # Tracker-only accuracy on a decoded synthetic campaign (for tuning).
  add_executable(windbob_track_eval track_eval.cc)
  target_link_libraries(windbob_track_eval PRIVATE windbob_angle_accuracy windbob_vision)
  # Fast (about 2 s: 4 s quarter-scale runs), so it runs with the rest.
  gtest_discover_tests(windbob_video_to_angles_test DISCOVERY_TIMEOUT 60)
  # A bob of any colour, two-coloured, with no still start (640x360, 4 s runs).
  add_executable(windbob_any_colour_bob_test any_colour_bob_test.cc)
  target_link_libraries(windbob_any_colour_bob_test PRIVATE windbob_angle_accuracy
    windbob_campaign_driver windbob_datasets windbob_vision GTest::gtest_main)
  gtest_discover_tests(windbob_any_colour_bob_test DISCOVERY_TIMEOUT 60)
endif()
