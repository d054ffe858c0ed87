add_executable(windbob-simulate main.cc)
target_link_libraries(windbob-simulate PRIVATE windbob_stage_cli windbob_model)
