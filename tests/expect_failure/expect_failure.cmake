# Passes only when a command fails cleanly for the expected reason: it must exit
# with a non-zero status (a crash or a timeout is not a failure it chose) and its
# standard output or error must match EXPECT_REGEX. ctest's WILL_FAIL alone
# passes on any failure, and PASS_REGULAR_EXPRESSION ignores the exit status.
#
#   cmake -DEXPECT_REGEX=<regex> -P expect_failure.cmake -- COMMAND [ARG...]
#
# In CMake, windbob_add_failure_test (top-level CMakeLists.txt)(NAME n REGEX r COMMAND c ...) adds one.
if(NOT DEFINED EXPECT_REGEX OR EXPECT_REGEX STREQUAL "")
  message(FATAL_ERROR "expect_failure: -DEXPECT_REGEX=<regex> is required")
endif()
set(cmd)
set(after_separator FALSE)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE ${last})
  if(after_separator)
    list(APPEND cmd "${CMAKE_ARGV${i}}")
  elseif(CMAKE_ARGV${i} STREQUAL "--")
    set(after_separator TRUE)
  endif()
endforeach()
if(NOT cmd)
  message(FATAL_ERROR "expect_failure: no command after --")
endif()
execute_process(COMMAND ${cmd} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JOIN " " shown ${cmd})
# The command and its output as they are (message(FATAL_ERROR) would reflow them).
message("command: ${shown}\nexit status: ${status}\noutput:\n${out}${err}")
if(NOT status MATCHES "^[0-9]+$")
  message(FATAL_ERROR "expect_failure: did not exit normally")
endif()
if(status EQUAL 0)
  message(FATAL_ERROR "expect_failure: succeeded, expected it to fail")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "expect_failure: failed, but the output does not match /${EXPECT_REGEX}/")
endif()
message("expect_failure: failed as expected, the output matches /${EXPECT_REGEX}/")
