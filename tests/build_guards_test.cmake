# Builds that would go wrong quietly stop with one clear line instead: an
# older standard than C++20, and -ffast-math (which removes the NaN checks)
# unless CRSPLINE_ALLOW_FAST_MATH says it is wanted.
# Run as: cmake -DCXX=<compiler> -DINCLUDE_DIR=<include> -DGLM_INCLUDE=<dirs> -DWORK=<dir>
#   -P build_guards_test.cmake

cmake_minimum_required(VERSION 3.25)

file(WRITE ${WORK}/guard.cpp "#include <crspline/crspline.hpp>\nint main() { return 0; }\n")

function(expect flags result text)
  separate_arguments(args UNIX_COMMAND "${flags}")
  set(includes -I${INCLUDE_DIR})
  foreach(dir IN LISTS GLM_INCLUDE)
    list(APPEND includes -I${dir})
  endforeach()
  execute_process(COMMAND ${CXX} ${args} -fsyntax-only ${includes} ${WORK}/guard.cpp
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(result STREQUAL "fail" AND code EQUAL 0)
    message(FATAL_ERROR "'${flags}' compiled; expected it to be refused")
  endif()
  if(result STREQUAL "pass" AND NOT code EQUAL 0)
    message(FATAL_ERROR "'${flags}' failed:\n${err}")
  endif()
  if(text)
    # The guard's message is the first diagnostic.
    string(REGEX MATCH "error: [^\n]*" first "${err}")
    if(NOT first MATCHES "${text}")
      message(FATAL_ERROR "'${flags}': first error is '${first}', expected '${text}'")
    endif()
  endif()
endfunction()

expect("-std=c++17" fail "crspline requires C\\+\\+20")
expect("-std=c++20 -ffast-math" fail "crspline: -ffast-math")
expect("-std=c++20 -ffast-math -DCRSPLINE_ALLOW_FAST_MATH" pass "")
expect("-std=c++20" pass "")
message(STATUS "build guards: C++17 and -ffast-math refused with one clear line")
