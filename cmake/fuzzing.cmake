# -DWINDBOB_FUZZ=ON (clang only; scripts/fuzz.sh): the libFuzzer harnesses of
# tests/fuzz, with everything they link built with coverage for the fuzzer and
# AddressSanitizer + UndefinedBehaviorSanitizer. Off, the build is unchanged;
# the harnesses' entry functions and their regression test build either way.
option(WINDBOB_FUZZ "Build the libFuzzer harnesses (clang; instruments the whole build)" OFF)
if(WINDBOB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WINDBOB_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
