add_executable(windbob-summarize main.cc)
target_link_libraries(windbob-summarize PRIVATE windbob_estimate_stages windbob_store CLI11::CLI11
                      spdlog::spdlog)
