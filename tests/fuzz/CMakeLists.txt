# Fuzzing (README "Fuzzing and sanitizers"). The entry functions are a library
# per parser, linking only what that parser needs; the regression test feeds
# them the seed corpora and every input a fuzzer once crashed on, in every
# build. The libFuzzer executables exist only with -DWINDBOB_FUZZ=ON (clang).
set(windbob_fuzz_targets
  "manifest:manifest_target.cc:windbob_config"
  "campaign_spec:campaign_spec_target.cc:windbob_datasets"
  "anemometer_log:anemometer_target.cc:windbob_anemometer"
  "image_sequence:image_sequence_target.cc:windbob_video"
  "video:video_target.cc:windbob_video")
set(windbob_fuzz_libraries)
foreach(entry ${windbob_fuzz_targets})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 source)
  list(GET parts 2 library)
  add_library(windbob_fuzz_${name} targets/${source})
  target_include_directories(windbob_fuzz_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(windbob_fuzz_${name} PUBLIC ${library})
  list(APPEND windbob_fuzz_libraries windbob_fuzz_${name})
  if(WINDBOB_FUZZ)
    add_executable(${name}_fuzzer harness/${name}_fuzzer.cc)
    target_link_libraries(${name}_fuzzer PRIVATE windbob_fuzz_${name})
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

add_executable(windbob_fuzz_regression_test regression_test.cc)
target_link_libraries(windbob_fuzz_regression_test PRIVATE ${windbob_fuzz_libraries} GTest::gtest_main)
target_compile_definitions(windbob_fuzz_regression_test PRIVATE
  WINDBOB_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(windbob_fuzz_regression_test DISCOVERY_TIMEOUT 60)
