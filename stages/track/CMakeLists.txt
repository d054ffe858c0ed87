add_executable(windbob-track main.cc)
target_link_libraries(windbob-track PRIVATE windbob_vision windbob_stage_common CLI11::CLI11 spdlog::spdlog)
