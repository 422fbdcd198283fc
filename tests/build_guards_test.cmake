# Builds that would go wrong quietly stop with one clear line instead: an
# older standard than C++20, and -ffast-math (which removes the NaN checks)
# unless CRSPLINE_ALLOW_FAST_MATH says it is wanted.
# C++17 is refused by every public header alone too, and by GCC and Clang both
# where both are installed, with exactly one error line.
# Run as: cmake -DCXX=<compiler> -DOTHER_CXX=<compiler or empty> -DINCLUDE_DIR=<include>
#   -DGLM_INCLUDE=<dirs> -DWORK=<dir> -P build_guards_test.cmake

cmake_minimum_required(VERSION 3.25)

file(WRITE ${WORK}/guard.cpp "#include <crspline/crspline.hpp>\nint main() { return 0; }\n")

set(includes -I${INCLUDE_DIR})
foreach(dir IN LISTS GLM_INCLUDE)
  list(APPEND includes -I${dir})
endforeach()

function(expect flags result text)
  separate_arguments(args UNIX_COMMAND "${flags}")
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

# One error line for C++17, whichever header comes first, and nothing after it
# (the file's own use of crspline names included).
# (version.hpp holds only macros, which any standard may read.)
file(GLOB headers RELATIVE ${INCLUDE_DIR} ${INCLUDE_DIR}/crspline/*.hpp)
list(REMOVE_ITEM headers crspline/version.hpp)
set(compilers ${CXX})
if(OTHER_CXX)
  list(APPEND compilers ${OTHER_CXX})
endif()
foreach(compiler IN LISTS compilers)
  foreach(header IN LISTS headers)
    file(WRITE ${WORK}/guard17.cpp
         "#include <${header}>\nint main() { crspline::CatmullRomCurve<3, float> c; }\n")
    execute_process(COMMAND ${compiler} -std=c++17 -fsyntax-only ${includes} ${WORK}/guard17.cpp
                    RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
    string(REGEX MATCHALL "error:[^\n]*" errors "${err}")
    list(LENGTH errors count)
    if(code EQUAL 0 OR NOT count EQUAL 1 OR NOT err MATCHES "crspline requires C\\+\\+20")
      message(FATAL_ERROR "${compiler} -std=c++17 on <${header}>: ${count} error lines, "
                          "expected one saying crspline requires C++20:\n${err}")
    endif()
  endforeach()
endforeach()
expect("-std=c++20 -ffast-math" fail "crspline: -ffast-math")
expect("-std=c++20 -ffast-math -DCRSPLINE_ALLOW_FAST_MATH" pass "")
expect("-std=c++20" pass "")
message(STATUS "build guards: C++17 and -ffast-math refused with one clear line")
