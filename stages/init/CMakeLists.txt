add_executable(windbob-init main.cc)
target_link_libraries(windbob-init PRIVATE windbob_init CLI11::CLI11)
add_test(NAME windbob_init_help COMMAND windbob-init --help)
