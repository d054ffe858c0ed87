add_executable(windbob-summarize main.cc)
target_link_libraries(windbob-summarize PRIVATE windbob_estimate_stages windbob_store CLI11::CLI11
                      spdlog::spdlog)
add_test(NAME windbob_summarize_help COMMAND windbob-summarize --help)
add_test(NAME windbob_summarize_bad_window COMMAND windbob-summarize --store x.sqlite --window-s -1)
set_tests_properties(windbob_summarize_bad_window PROPERTIES WILL_FAIL TRUE)
