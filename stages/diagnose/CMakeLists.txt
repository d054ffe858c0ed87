add_executable(windbob-diagnose main.cc)
target_link_libraries(windbob-diagnose PRIVATE windbob_diagnose CLI11::CLI11 spdlog::spdlog)
