add_executable(windbob-simulate main.cc)
target_link_libraries(windbob-simulate PRIVATE windbob_model CLI11::CLI11 spdlog::spdlog)
