add_executable(windbob-diagnose main.cc)
target_link_libraries(windbob-diagnose PRIVATE windbob_stage_common windbob_diagnose windbob_summary CLI11::CLI11 spdlog::spdlog)
