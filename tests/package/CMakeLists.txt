# A tiny consumer of crspline, built by ctest --build-and-test in three ways:
# CRSPLINE_CONSUME = find_package (from an installed prefix), add_subdirectory
# or fetchcontent (both from CRSPLINE_SOURCE_DIR).
cmake_minimum_required(VERSION 3.25)
project(crspline_consumer LANGUAGES CXX)

set(CRSPLINE_CONSUME "find_package" CACHE STRING "How to bring crspline in")

if(CRSPLINE_CONSUME STREQUAL "find_package")
  find_package(crspline 0.3 CONFIG REQUIRED)
elseif(CRSPLINE_CONSUME STREQUAL "add_subdirectory")
  add_subdirectory(${CRSPLINE_SOURCE_DIR} crspline)
elseif(CRSPLINE_CONSUME STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(crspline SOURCE_DIR ${CRSPLINE_SOURCE_DIR})
  FetchContent_MakeAvailable(crspline)
else()
  message(FATAL_ERROR "unknown CRSPLINE_CONSUME '${CRSPLINE_CONSUME}'")
endif()

# As a subproject crspline must bring the library and nothing else.
foreach(target crspline_tests svg_curves crspline_bench)
  if(TARGET ${target})
    message(FATAL_ERROR "crspline leaked its own target '${target}' into a consumer")
  endif()
endforeach()

add_executable(app main.cpp)
target_link_libraries(app PRIVATE crspline::crspline)
target_compile_features(app PRIVATE cxx_std_20)
enable_testing()
add_test(NAME app COMMAND app)
