add_executable(windbob-init main.cc)
target_link_libraries(windbob-init PRIVATE windbob_stage_cli windbob_init)
add_test(NAME windbob_init_help COMMAND windbob-init --help)
