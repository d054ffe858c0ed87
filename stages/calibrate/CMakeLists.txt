add_executable(windbob-calibrate main.cc)
target_link_libraries(windbob-calibrate PRIVATE windbob_stage_cli windbob_calibrate)
