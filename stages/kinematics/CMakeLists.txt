add_executable(windbob-kinematics main.cc)
target_link_libraries(windbob-kinematics PRIVATE windbob_stage_common windbob_kinematics CLI11::CLI11 spdlog::spdlog)
