add_executable(windbob-calibrate main.cc)
target_link_libraries(windbob-calibrate PRIVATE windbob_calibrate CLI11::CLI11 spdlog::spdlog)
