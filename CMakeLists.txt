cmake_minimum_required(VERSION 3.25)

project(
  crspline
  VERSION 0.3.0
  DESCRIPTION "Header-only C++20 cubic Hermite and Catmull-Rom curves on GLM vectors"
  LANGUAGES CXX)

include(cmake/dependencies.cmake)

# ---- The library: one INTERFACE target and its header set -------------------

add_library(crspline INTERFACE)
add_library(crspline::crspline ALIAS crspline)
target_compile_features(crspline INTERFACE cxx_std_20)
target_link_libraries(crspline INTERFACE glm::glm)
target_sources(
  crspline
  INTERFACE FILE_SET
            HEADERS
            BASE_DIRS
            include
            FILES
            include/crspline/akima.hpp
            include/crspline/catmull_rom_curve.hpp
            include/crspline/channels.hpp
            include/crspline/concepts.hpp
            include/crspline/config.hpp
            include/crspline/crspline.hpp
            include/crspline/cubic_spline.hpp
            include/crspline/cursor.hpp
            include/crspline/error.hpp
            include/crspline/fit.hpp
            include/crspline/frames.hpp
            include/crspline/hermite_curve.hpp
            include/crspline/hermite_segment.hpp
            include/crspline/kochanek_bartels.hpp
            include/crspline/measured.hpp
            include/crspline/options.hpp
            include/crspline/path_orientation.hpp
            include/crspline/pchip.hpp
            include/crspline/rotation_curve.hpp
            include/crspline/rotation_sampler.hpp
            include/crspline/timing.hpp
            include/crspline/version.hpp
            include/crspline/detail/akima.hpp
            include/crspline/detail/algorithm.hpp
            include/crspline/detail/arc_length.hpp
            include/crspline/detail/batch_kernels.hpp
            include/crspline/detail/batch_evaluate.hpp
            include/crspline/detail/catmull_rom.hpp
            include/crspline/detail/closest_point.hpp
            include/crspline/detail/cubic_spline.hpp
            include/crspline/detail/differential.hpp
            include/crspline/detail/dual.hpp
            include/crspline/detail/flatten.hpp
            include/crspline/detail/glm_vectors.hpp
            include/crspline/detail/hermite_basis.hpp
            include/crspline/detail/hermite_build.hpp
            include/crspline/detail/hermite_evaluate.hpp
            include/crspline/detail/hermite_storage.hpp
            include/crspline/detail/jerk_smoothing.hpp
            include/crspline/detail/key_fit.hpp
            include/crspline/detail/kochanek_bartels.hpp
            include/crspline/detail/local_edit.hpp
            include/crspline/detail/memory.hpp
            include/crspline/detail/motion_profile.hpp
            include/crspline/detail/pchip.hpp
            include/crspline/detail/platform.hpp
            include/crspline/detail/piecewise_hermite.hpp
            include/crspline/detail/polynomial_roots.hpp
            include/crspline/detail/power_form.hpp
            include/crspline/detail/quaternion.hpp
            include/crspline/detail/quadrature.hpp
            include/crspline/detail/scaling.hpp
            include/crspline/detail/smoothing_spline.hpp
            include/crspline/detail/speed_envelope.hpp
            include/crspline/detail/segment_boxes.hpp
            include/crspline/detail/segment_lookup.hpp
            include/crspline/detail/validation.hpp
            include/crspline/detail/vec_math.hpp)

# Every header must compile on its own: `all_verify_interface_header_sets`.
set_target_properties(crspline PROPERTIES VERIFY_INTERFACE_HEADER_SETS ${PROJECT_IS_TOP_LEVEL})

# ---- Options: everything but the library is for crspline's own developers ---

option(CRSPLINE_BUILD_TESTS "Build crspline's tests" ${PROJECT_IS_TOP_LEVEL})
option(CRSPLINE_BUILD_EXAMPLES "Build crspline's example programs" ${PROJECT_IS_TOP_LEVEL})
option(CRSPLINE_BUILD_BENCHMARKS "Build crspline's Google Benchmark programs" OFF)
option(CRSPLINE_BUILD_FUZZERS "Build the libFuzzer target (Clang)" OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_SKIP_INSTALL_RULES)
  set(crspline_install_default ON)
else()
  set(crspline_install_default OFF)
endif()
option(CRSPLINE_INSTALL "Generate crspline's install rules" ${crspline_install_default})
if(CRSPLINE_INSTALL AND CMAKE_SKIP_INSTALL_RULES)
  message(STATUS "crspline: CMAKE_SKIP_INSTALL_RULES is set, so no install rules")
  set(CRSPLINE_INSTALL OFF)
endif()
option(CRSPLINE_WARNINGS_AS_ERRORS "Treat warnings in crspline's own targets as errors" OFF)

if(CRSPLINE_BUILD_TESTS OR CRSPLINE_BUILD_EXAMPLES OR CRSPLINE_BUILD_BENCHMARKS)
  include(cmake/warnings.cmake)
endif()

if(CRSPLINE_INSTALL)
  include(cmake/install.cmake)
endif()

if(CRSPLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CRSPLINE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(CRSPLINE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# API reference: `docs` target when Doxygen is installed (top level only).
if(PROJECT_IS_TOP_LEVEL)
  find_package(Doxygen QUIET)
  if(DOXYGEN_FOUND)
    configure_file(docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
    add_custom_target(
      docs
      COMMAND Doxygen::doxygen ${PROJECT_BINARY_DIR}/Doxyfile
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      COMMENT "API reference (warnings are errors)")
  endif()
endif()
