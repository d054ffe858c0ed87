cmake_minimum_required(VERSION 3.20)
project(windbob VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)
include(cmake/fuzzing.cmake)

# Code version stored with every stage run, so a rebuilt stage redoes stale work.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE WINDBOB_GIT_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT WINDBOB_GIT_VERSION)
  set(WINDBOB_GIT_VERSION "unknown")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

enable_testing()
include(GoogleTest)

# A test that passes only when COMMAND exits non-zero AND its output matches
# REGEX (tests/expect_failure/expect_failure.cmake): WILL_FAIL alone passes on
# any failure, for any reason. A target name as the command's first word is
# replaced by its file.
function(windbob_add_failure_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;REGEX" "COMMAND")
  list(POP_FRONT arg_COMMAND program)
  if(TARGET ${program})
    set(program $<TARGET_FILE:${program}>)
  endif()
  add_test(NAME ${arg_NAME}
           COMMAND ${CMAKE_COMMAND} -DEXPECT_REGEX=${arg_REGEX}
                   -P ${PROJECT_SOURCE_DIR}/tests/expect_failure/expect_failure.cmake
                   -- ${program} ${arg_COMMAND})
endfunction()

# Every folder with a CMakeLists.txt under these roots is one module; adding a
# module never needs an edit here. Targets may refer to each other in any order.
set(WINDBOB_STAGE_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${WINDBOB_STAGE_BIN_DIR})
foreach(root pipeline stages datasets reports tests web)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_SOURCE_DIR}/${root}
       ${CMAKE_SOURCE_DIR}/${root}/*)
  list(SORT children)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${root}/CMakeLists.txt)
    add_subdirectory(${root})
  endif()
  foreach(child ${children})
    if(IS_DIRECTORY ${CMAKE_SOURCE_DIR}/${root}/${child}
       AND EXISTS ${CMAKE_SOURCE_DIR}/${root}/${child}/CMakeLists.txt)
      add_subdirectory(${root}/${child})
    endif()
  endforeach()
endforeach()

include(cmake/packaging.cmake)
