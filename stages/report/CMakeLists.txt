add_executable(windbob-report main.cc)
target_link_libraries(windbob-report PRIVATE windbob_stage_common windbob_reports)
