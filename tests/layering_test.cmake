# detail/ is a layer: its headers include other detail/ headers and, of the
# public ones, only concepts.hpp, config.hpp, options.hpp and error.hpp, never
# a header that defines a curve class. The umbrella header includes every
# public header. Run as: cmake -DINCLUDE_DIR=<include/crspline> -P layering_test.cmake

cmake_minimum_required(VERSION 3.25)

set(allowed concepts.hpp config.hpp options.hpp error.hpp)
file(GLOB detail_headers "${INCLUDE_DIR}/detail/*.hpp")
set(broken "")
foreach(header IN LISTS detail_headers)
  file(STRINGS "${header}" includes REGEX "^#include \"\\.\\./")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"\\.\\./([^\"]+)\".*$" "\\1" target "${line}")
    if(NOT target IN_LIST allowed)
      get_filename_component(name "${header}" NAME)
      list(APPEND broken "detail/${name} includes ../${target}")
    endif()
  endforeach()
endforeach()

file(GLOB public_headers RELATIVE "${INCLUDE_DIR}" "${INCLUDE_DIR}/*.hpp")
file(READ "${INCLUDE_DIR}/crspline.hpp" umbrella)
foreach(header IN LISTS public_headers)
  if(NOT header STREQUAL "crspline.hpp" AND NOT umbrella MATCHES "#include \"${header}\"")
    list(APPEND broken "crspline.hpp does not include ${header}")
  endif()
endforeach()

if(broken)
  list(JOIN broken "\n  " report)
  message(FATAL_ERROR "layering broken:\n  ${report}")
endif()
list(LENGTH detail_headers count)
message(STATUS "layering: ${count} detail headers checked, umbrella complete")
