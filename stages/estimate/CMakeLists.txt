add_executable(windbob-estimate main.cc)
target_link_libraries(windbob-estimate PRIVATE windbob_estimate_stages CLI11::CLI11 spdlog::spdlog)
