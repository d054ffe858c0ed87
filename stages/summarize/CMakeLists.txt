add_executable(windbob-summarize main.cc)
target_link_libraries(windbob-summarize PRIVATE windbob_stage_common windbob_summary windbob_store CLI11::CLI11
                      spdlog::spdlog)
add_test(NAME windbob_summarize_help COMMAND windbob-summarize --help)

# A real store (the report tests' synthetic campaign, with estimates), so that a
# bad --window-s is the only thing wrong: the same store with a good window
# summarises, with -1 it is refused for the window.
set(store ${CMAKE_CURRENT_BINARY_DIR}/summarize_test.sqlite)
add_test(NAME windbob_summarize_store
  COMMAND sh -c "rm -f '${store}' && exec '$<TARGET_FILE:windbob_reports_test_store>' '${store}'")
set_tests_properties(windbob_summarize_store PROPERTIES FIXTURES_SETUP summarize_store)
add_test(NAME windbob_summarize_good_window
  COMMAND windbob-summarize --store ${store} --window-s 5 --force)
set_tests_properties(windbob_summarize_good_window PROPERTIES FIXTURES_REQUIRED summarize_store
  RESOURCE_LOCK summarize_store)
windbob_add_failure_test(NAME windbob_summarize_bad_window
  REGEX "--window-s: Value -1"
  COMMAND windbob-summarize --store ${store} --window-s -1)
set_tests_properties(windbob_summarize_bad_window PROPERTIES FIXTURES_REQUIRED summarize_store
  RESOURCE_LOCK summarize_store)
