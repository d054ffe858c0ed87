# Two `windbob run` started half a second apart on one store: the second waits
# for the first (naming it), then finds every stage fresh; no stage runs twice.
if(TARGET windbob_datasets AND TARGET windbob_vision)
  add_executable(windbob_store_lock_test concurrent_runs_test.cc)
  target_link_libraries(windbob_store_lock_test PRIVATE windbob_datasets windbob_store GTest::gtest_main)
  target_compile_definitions(windbob_store_lock_test PRIVATE WINDBOB_BIN="$<TARGET_FILE:windbob>")
  add_dependencies(windbob_store_lock_test windbob)
  gtest_discover_tests(windbob_store_lock_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
