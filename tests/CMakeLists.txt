# crspline's tests: Catch2 (v3 when installed, else v2), compile-time tests
# and a program built without exceptions.

find_package(Catch2 3 CONFIG QUIET)
if(Catch2_FOUND)
  set(CRSPLINE_CATCH2_MAJOR 3)
else()
  find_package(Catch2 2 CONFIG QUIET)
  if(NOT Catch2_FOUND)
    message(
      FATAL_ERROR
        "crspline's tests need Catch2 (v2 or v3). Install it (Debian/Ubuntu: apt-get install "
        "catch2; Fedora: dnf install catch2-devel; Homebrew: brew install catch2; vcpkg: vcpkg "
        "install catch2) or configure with -DCRSPLINE_BUILD_TESTS=OFF.")
  endif()
  set(CRSPLINE_CATCH2_MAJOR 2)
endif()
message(STATUS "crspline: testing with Catch2 v${CRSPLINE_CATCH2_MAJOR}")

# A test program's Catch2: v3's main, or ours (main.cpp) with v2, compiled
# once for every test program (Catch2's runner is half a minute a compile).
if(CRSPLINE_CATCH2_MAJOR EQUAL 2)
  add_library(crspline_catch2_main OBJECT main.cpp)
  target_link_libraries(crspline_catch2_main PRIVATE crspline::crspline Catch2::Catch2)
  target_compile_definitions(crspline_catch2_main PRIVATE CRSPLINE_CATCH2_MAJOR=2)
endif()
function(crspline_link_catch2 target)
  if(CRSPLINE_CATCH2_MAJOR EQUAL 3)
    target_link_libraries(${target} PRIVATE Catch2::Catch2WithMain)
  else()
    target_link_libraries(${target} PRIVATE crspline_catch2_main Catch2::Catch2)
  endif()
  target_compile_definitions(${target} PRIVATE CRSPLINE_CATCH2_MAJOR=${CRSPLINE_CATCH2_MAJOR})
endfunction()

add_executable(
  crspline_tests
  accuracy_test.cpp
  batch_test.cpp
  catmull_rom_curve_test.cpp
  channels_test.cpp
  edit_test.cpp
  extrapolation_test.cpp
  fit_test.cpp
  flatten_test.cpp
  geometry_test.cpp
  curve_errors_test.cpp
  cursor_test.cpp
  hermite_segment_test.cpp
  frames_test.cpp
  measured_test.cpp
  measured_edit_test.cpp
  hermite_curve_test.cpp
  interpolation_test.cpp
  layout_test.cpp
  rotation_curve_test.cpp
  rotation_sampler_test.cpp
  scipy_reference_test.cpp
  tangent_rules_test.cpp)
crspline_link_catch2(crspline_tests)
target_link_libraries(crspline_tests PRIVATE crspline::crspline)
target_compile_definitions(crspline_tests
                           PRIVATE CRSPLINE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
crspline_target_warnings(crspline_tests)
add_test(NAME crspline_tests COMMAND crspline_tests --order rand --warn NoAssertions)

# The dense scan of arc-length inversion, in a program of its own built with
# optimization in every preset: a million inversions take a second there.
add_executable(crspline_length_scan_tests length_scan_test.cpp)
crspline_link_catch2(crspline_length_scan_tests)
target_link_libraries(crspline_length_scan_tests PRIVATE crspline::crspline)
target_compile_options(crspline_length_scan_tests PRIVATE -O2)
crspline_target_warnings(crspline_length_scan_tests)
add_test(NAME length_scan_tests COMMAND crspline_length_scan_tests --order rand
                                        --warn NoAssertions)

# A glTF clip against three.js playing the same file (fixtures made by
# data/make_three_clip.mjs), when tinygltf is there to read it.
find_package(TinyGLTF CONFIG QUIET)
if(TinyGLTF_FOUND)
  add_executable(crspline_three_clip_test three_clip_test.cpp)
  crspline_link_catch2(crspline_three_clip_test)
  target_link_libraries(crspline_three_clip_test PRIVATE crspline::crspline TinyGLTF::TinyGLTF)
  target_include_directories(crspline_three_clip_test PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_compile_definitions(
    crspline_three_clip_test PRIVATE CRSPLINE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                     CRSPLINE_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/testdata")
  crspline_target_warnings(crspline_three_clip_test)
  add_test(NAME three_clip_test COMMAND crspline_three_clip_test --warn NoAssertions)
else()
  message(STATUS "crspline: tinygltf not found, the three.js clip comparison is not built")
endif()

# TimedPath against its dense reference (200,000 steps a curve), optimized
# in every preset as the length scan is.
add_executable(crspline_timing_tests timing_test.cpp)
crspline_link_catch2(crspline_timing_tests)
target_link_libraries(crspline_timing_tests PRIVATE crspline::crspline)
target_compile_options(crspline_timing_tests PRIVATE -O2)
crspline_target_warnings(crspline_timing_tests)
add_test(NAME timing_tests COMMAND crspline_timing_tests --order rand --warn NoAssertions)

find_package(Threads REQUIRED)
# The tests that start threads, in a program of their own: the tsan preset
# builds and runs only this one.
add_executable(crspline_thread_tests thread_test.cpp)
crspline_link_catch2(crspline_thread_tests)
target_link_libraries(crspline_thread_tests PRIVATE crspline::crspline Threads::Threads)
crspline_target_warnings(crspline_thread_tests)
add_test(NAME thread_tests COMMAND crspline_thread_tests --order rand --warn NoAssertions)

# The batch kernels' AVX2 path (vec3 float) needs -mavx2 -mfma, which the
# default flags leave out: the batch tests again with them, on a machine
# that runs them.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs(
    "#include <immintrin.h>
int main() {
  __m256 a = _mm256_set1_ps(1.0f);
  a = _mm256_fmadd_ps(a, a, a);
  return _mm256_cvtss_f32(a) == 2.0f ? 0 : 1;
}"
    CRSPLINE_HOST_RUNS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  if(CRSPLINE_HOST_RUNS_AVX2)
    add_executable(crspline_avx2_tests batch_test.cpp)
    crspline_link_catch2(crspline_avx2_tests)
    target_link_libraries(crspline_avx2_tests PRIVATE crspline::crspline)
    target_compile_definitions(crspline_avx2_tests PRIVATE CRSPLINE_TEST_AVX2_KERNEL=1)
    target_compile_options(crspline_avx2_tests PRIVATE -mavx2 -mfma)
    crspline_target_warnings(crspline_avx2_tests)
    add_test(NAME crspline_avx2_tests COMMAND crspline_avx2_tests --order rand --warn NoAssertions)
  endif()
endif()

# TimedPath::sample stages its blocks by transposing records in AVX
# registers where the file is built with AVX: the sampling tests again with
# -mavx2 -mfma (x86-64-v3), on a machine that runs them.
if(CRSPLINE_HOST_RUNS_AVX2)
  add_executable(crspline_avx2_timing_tests timing_test.cpp)
  crspline_link_catch2(crspline_avx2_timing_tests)
  target_link_libraries(crspline_avx2_timing_tests PRIVATE crspline::crspline)
  target_compile_options(crspline_avx2_timing_tests PRIVATE -O2 -mavx2 -mfma)
  crspline_target_warnings(crspline_avx2_timing_tests)
  add_test(NAME avx2_timing_tests COMMAND crspline_avx2_timing_tests "[sample]" --order rand
                                          --warn NoAssertions)
endif()

# Files built for different instruction sets share no crspline function: a
# file built with -mavx2 -mfma linked before a portable one, whose code then
# runs on a CPU without AVX (qemu-user's Nehalem), and, where this machine has
# AVX2, both files' results compared. Optimized, as such files are built: at
# -O0 GLM's and the standard library's own functions are out of line and shared.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_executable(crspline_isa_mix isa/avx2_part.cpp isa/portable_main.cpp)
  set_source_files_properties(isa/avx2_part.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  target_link_libraries(crspline_isa_mix PRIVATE crspline::crspline)
  target_compile_options(crspline_isa_mix PRIVATE -O2)
  crspline_target_warnings(crspline_isa_mix)
  find_program(CRSPLINE_QEMU_X86_64 qemu-x86_64)
  # Sanitizer runtimes do not start under qemu-user.
  if(CRSPLINE_QEMU_X86_64 AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    add_test(NAME isa_mix_on_cpu_without_avx COMMAND ${CRSPLINE_QEMU_X86_64} -cpu Nehalem
                                                     $<TARGET_FILE:crspline_isa_mix>)
  elseif(NOT CRSPLINE_QEMU_X86_64)
    message(STATUS "crspline: qemu-x86_64 not found (Debian: qemu-user): the mixed-ISA test "
                   "does not run on a CPU without AVX")
  endif()
  if(CRSPLINE_HOST_RUNS_AVX2)
    add_test(NAME isa_mix_both_paths COMMAND crspline_isa_mix both)
  endif()
endif()

# The README's code must compile and run as pasted: every ```cpp block, each
# in its own scope, in order, followed by readme_tour.cpp's check of what it claims.
file(READ ${PROJECT_SOURCE_DIR}/README.md crspline_readme)
# C++'s semicolons would split the CMake list of blocks: stand-ins until written.
string(REPLACE ";" "@semicolon@" crspline_readme "${crspline_readme}")
string(REGEX MATCHALL "```cpp\n[^`]*```" crspline_readme_blocks "${crspline_readme}")
if(NOT crspline_readme_blocks)
  message(FATAL_ERROR "README.md has no ```cpp block for tests/readme_tour.cpp")
endif()
set(crspline_readme_code "")
set(crspline_readme_block 0)
foreach(block IN LISTS crspline_readme_blocks)
  math(EXPR crspline_readme_block "${crspline_readme_block} + 1")
  string(REGEX REPLACE "^```cpp\n(.*)```$" "\\1" body "${block}")
  string(APPEND crspline_readme_code "{\n${body}CRSPLINE_README_CHECK_${crspline_readme_block}\n}\n")
endforeach()
string(REPLACE "@semicolon@" ";" crspline_readme_code "${crspline_readme_code}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme/readme_tour.inc "${crspline_readme_code}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
add_executable(crspline_readme_tour readme_tour.cpp)
target_include_directories(crspline_readme_tour PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/readme)
target_link_libraries(crspline_readme_tour PRIVATE crspline::crspline)
crspline_target_warnings(crspline_readme_tour)
# The tour names results it does not use again.
target_compile_options(crspline_readme_tour PRIVATE -Wno-unused-variable
                                                    -Wno-unused-but-set-variable)
add_test(NAME readme_tour COMMAND crspline_readme_tour)

# detail/ never includes a public class header; the umbrella has every header.
add_test(NAME detail_layering COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include/crspline
                                      -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.cmake)

# An older standard and -ffast-math stop with one clear line.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    find_program(CRSPLINE_OTHER_CXX NAMES clang++)
  else()
    find_program(CRSPLINE_OTHER_CXX NAMES g++)
  endif()
  if(NOT CRSPLINE_OTHER_CXX)
    set(CRSPLINE_OTHER_CXX "")
  endif()
  add_test(NAME build_guards
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DOTHER_CXX=${CRSPLINE_OTHER_CXX}
                   -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
                   "-DGLM_INCLUDE=$<TARGET_PROPERTY:glm::glm,INTERFACE_INCLUDE_DIRECTORIES>"
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_guards_test.cmake)
endif()

# static_assert-only tests: building this library is running them.
add_library(crspline_static_tests OBJECT static/curve_static.cpp static/curve_kinds_static.cpp
                                         static/segment_static.cpp
                                         static/version_static.cpp)
target_link_libraries(crspline_static_tests PRIVATE crspline::crspline)
target_compile_definitions(
  crspline_static_tests
  PRIVATE CRSPLINE_PROJECT_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
          CRSPLINE_PROJECT_VERSION_MINOR=${PROJECT_VERSION_MINOR}
          CRSPLINE_PROJECT_VERSION_PATCH=${PROJECT_VERSION_PATCH})
crspline_target_warnings(crspline_static_tests)

# Engines often build without exceptions or RTTI: try_create must serve them.
if(NOT MSVC)
  add_executable(crspline_no_exceptions_test no_exceptions_test.cpp)
  target_link_libraries(crspline_no_exceptions_test PRIVATE crspline::crspline)
  target_compile_options(crspline_no_exceptions_test PRIVATE -fno-exceptions -fno-rtti)
  crspline_target_warnings(crspline_no_exceptions_test)
  add_test(NAME crspline_no_exceptions_test COMMAND crspline_no_exceptions_test)
endif()

add_subdirectory(fuzz)

# Consumers: an installed package through find_package and pkg-config, and
# the source tree through add_subdirectory and FetchContent.
if(CRSPLINE_INSTALL)
  set(prefix ${PROJECT_BINARY_DIR}/package-prefix)
  add_test(NAME package_install COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix
                                        ${prefix})
  set_tests_properties(package_install PROPERTIES FIXTURES_SETUP crspline_installed)
  # The licence travels with the installed headers.
  include(GNUInstallDirs)
  add_test(NAME package_license COMMAND ${CMAKE_COMMAND} -E cat ${prefix}/${CMAKE_INSTALL_DOCDIR}/LICENSE)
  set_tests_properties(package_license PROPERTIES FIXTURES_REQUIRED crspline_installed
                                                  PASS_REGULAR_EXPRESSION "MIT License")
  add_test(
    NAME package_find_package
    COMMAND
      ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/package
      ${CMAKE_CURRENT_BINARY_DIR}/consumer-find-package --build-generator ${CMAKE_GENERATOR}
      --build-options -DCRSPLINE_CONSUME=find_package -DCMAKE_PREFIX_PATH=${prefix}
      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} --test-command ${CMAKE_CTEST_COMMAND}
      --output-on-failure)
  set_tests_properties(package_find_package PROPERTIES FIXTURES_REQUIRED crspline_installed)
  # GLM installed as bare headers, without glmConfig.cmake: the installed
  # config must find it as crspline's own build does.
  add_test(
    NAME package_find_package_glm_headers_only
    COMMAND
      ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/package
      ${CMAKE_CURRENT_BINARY_DIR}/consumer-glm-headers-only --build-generator ${CMAKE_GENERATOR}
      --build-options -DCRSPLINE_CONSUME=find_package -DCMAKE_PREFIX_PATH=${prefix}
      -DCMAKE_DISABLE_FIND_PACKAGE_glm=TRUE -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
  set_tests_properties(package_find_package_glm_headers_only PROPERTIES FIXTURES_REQUIRED
                                                                        crspline_installed)
  find_program(CRSPLINE_PKG_CONFIG pkg-config)
  if(CRSPLINE_PKG_CONFIG)
    add_test(
      NAME package_pkg_config
      COMMAND
        ${CMAKE_COMMAND} -DPREFIX=${prefix} -DCXX=${CMAKE_CXX_COMPILER}
        -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package/main.cpp
        -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/consumer-pkg-config -P
        ${CMAKE_CURRENT_SOURCE_DIR}/package/pkg_config_test.cmake)
    set_tests_properties(package_pkg_config PROPERTIES FIXTURES_REQUIRED crspline_installed)
  endif()
endif()
foreach(way add_subdirectory fetchcontent)
  add_test(
    NAME package_${way}
    COMMAND
      ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/package
      ${CMAKE_CURRENT_BINARY_DIR}/consumer-${way} --build-generator ${CMAKE_GENERATOR}
      --build-options -DCRSPLINE_CONSUME=${way} -DCRSPLINE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} --test-command ${CMAKE_CTEST_COMMAND}
      --output-on-failure)
endforeach()
