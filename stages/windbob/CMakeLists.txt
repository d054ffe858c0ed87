add_executable(windbob main.cc)
target_link_libraries(windbob PRIVATE windbob_campaign_driver CLI11::CLI11 spdlog::spdlog)
