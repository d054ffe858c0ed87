# The failure-test helper itself: it accepts a clean failure whose output names
# the reason, and rejects a success, a failure for another reason and a crash.
set(script ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set(missing /nonexistent/windbob_expect_failure_probe)
windbob_add_failure_test(NAME expect_failure_accepts_a_failure_naming_its_reason
  REGEX "windbob_expect_failure_probe: no such file"
  COMMAND ${CMAKE_COMMAND} -E cat ${missing})
windbob_add_failure_test(NAME expect_failure_rejects_a_success
  REGEX "succeeded, expected it to fail"
  COMMAND ${CMAKE_COMMAND} -DEXPECT_REGEX=anything -P ${script} -- ${CMAKE_COMMAND} -E true)
windbob_add_failure_test(NAME expect_failure_rejects_another_reason
  REGEX "the output does not match"
  COMMAND ${CMAKE_COMMAND} -DEXPECT_REGEX=another_reason -P ${script} --
          ${CMAKE_COMMAND} -E cat ${missing})
windbob_add_failure_test(NAME expect_failure_rejects_a_crash
  REGEX "did not exit normally"
  COMMAND ${CMAKE_COMMAND} -DEXPECT_REGEX=anything -P ${script} -- sh -c "kill -SEGV $$")
