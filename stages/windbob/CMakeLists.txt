add_executable(windbob main.cc)
target_link_libraries(windbob PRIVATE windbob_stage_cli windbob_campaign_driver)

# `windbob STAGE ARGS` runs windbob-STAGE: the stage's own help comes back, with
# its options; its exit status and message pass through unchanged.
set(windbob $<TARGET_FILE:windbob>)
add_test(NAME windbob_stage_help
  COMMAND sh -c "out=$('${windbob}' decode --help) && echo \"$out\" | grep -q windbob-decode && echo \"$out\" | grep -q -- --image-fps")
add_test(NAME windbob_help_lists_stages
  COMMAND sh -c "out=$('${windbob}' --help) || exit 1; for s in run init decode track kinematics fit estimate summarize diagnose report simulate synth; do echo \"$out\" | grep -Eq \"^  $s \" || { echo \"--help lacks $s\"; exit 1; }; done")
add_test(NAME windbob_stage_exit_status
  COMMAND sh -c "out=$('${windbob}' estimate --store /nonexistent/windbob.sqlite 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 2 ] && echo \"$out\" | grep -q 'no such store'")
windbob_add_failure_test(NAME windbob_unknown_command
  REGEX "'decdoe' is not a windbob command; the commands are run, init, decode"
  COMMAND windbob decdoe --store S)
add_test(NAME windbob_unknown_command_status
  COMMAND sh -c "'${windbob}' decdoe 2>/dev/null; [ $? -eq 2 ]")
# A windbob with no stage beside it finds the stage on PATH, or says it cannot.
set(alone ${CMAKE_CURRENT_BINARY_DIR}/alone)
add_test(NAME windbob_stage_on_path
  COMMAND sh -c "mkdir -p '${alone}' && cp '${windbob}' '${alone}/' && PATH='$<TARGET_FILE_DIR:windbob-decode>':$PATH '${alone}/windbob' decode --help | grep -q -- --image-fps")
add_test(NAME windbob_stage_missing
  COMMAND sh -c "mkdir -p '${alone}' && cp '${windbob}' '${alone}/' && out=$(PATH=/nonexistent '${alone}/windbob' decode --help 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 127 ] && echo \"$out\" | grep -q 'cannot run windbob-decode'")
set_tests_properties(windbob_stage_on_path windbob_stage_missing PROPERTIES RESOURCE_LOCK windbob_alone)
