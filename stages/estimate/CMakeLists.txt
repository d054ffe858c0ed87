add_executable(windbob-estimate main.cc)
target_link_libraries(windbob-estimate PRIVATE windbob_stage_common windbob_estimate_stages CLI11::CLI11 spdlog::spdlog)
add_test(NAME windbob_estimate_help COMMAND windbob-estimate --help)
windbob_add_failure_test(NAME windbob_estimate_missing_store
  REGEX "/nonexistent/windbob.sqlite: no such store"
  COMMAND windbob-estimate --store /nonexistent/windbob.sqlite)
