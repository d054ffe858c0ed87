# What the executables' mains share. windbob_stage_cli: -v, the log, exit
# statuses and the form of an error (command_line.h, exit_status.h), for every
# executable. windbob_stage_common adds what the stages on a store share: the
# common options, the store's writer lock a stage run on its own takes, and the
# loop of a per-run stage over the store's runs, logging each run's outcome
# (spdlog, which the store does not use).
add_library(windbob_stage_cli INTERFACE)
target_include_directories(windbob_stage_cli INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_stage_cli INTERFACE spdlog::spdlog CLI11::CLI11)
add_library(windbob_stage_common INTERFACE)
target_link_libraries(windbob_stage_common INTERFACE windbob_stage_cli windbob_store)
