# A full disk and a read-only store under `windbob run`: a clear error naming
# the file, and the store's earlier contents intact and usable. Needs root (it
# mounts a small tmpfs); skipped otherwise.
if(TARGET windbob_datasets AND TARGET windbob_vision)
  add_executable(windbob_resource_faults_test resource_faults_test.cc)
  target_link_libraries(windbob_resource_faults_test PRIVATE windbob_datasets windbob_store GTest::gtest_main)
  target_compile_definitions(windbob_resource_faults_test PRIVATE WINDBOB_BIN="$<TARGET_FILE:windbob>"
    WINDBOB_BIN_DIR="$<TARGET_FILE_DIR:windbob>")
  add_dependencies(windbob_resource_faults_test windbob windbob-summarize)
  gtest_discover_tests(windbob_resource_faults_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
