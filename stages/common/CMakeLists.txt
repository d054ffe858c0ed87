# What the stage executables share: the loop of a per-run stage over the store's
# runs, logging each run's outcome (spdlog, which the store does not use), the
# store's writer lock a stage run on its own takes, and the common options and
# error handling of their mains.
add_library(windbob_stage_common INTERFACE)
target_include_directories(windbob_stage_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(windbob_stage_common INTERFACE windbob_store spdlog::spdlog CLI11::CLI11)
