add_executable(windbob-decode main.cc)
target_link_libraries(windbob-decode PRIVATE windbob_video windbob_stage_common CLI11::CLI11 spdlog::spdlog)
