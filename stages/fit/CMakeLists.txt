add_executable(windbob-fit main.cc)
target_link_libraries(windbob-fit PRIVATE windbob_stage_common windbob_fit CLI11::CLI11 spdlog::spdlog)
