add_executable(windbob-synth main.cc)
target_link_libraries(windbob-synth PRIVATE windbob_stage_cli windbob_datasets)
