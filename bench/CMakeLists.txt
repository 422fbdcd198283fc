# Google Benchmark programs: crspline beside GLM, Boost.Math (when its headers
# are present: comparison only, never a dependency of the library), a plain
# loop and a store-only kernel, all in one binary and one run.

find_package(benchmark CONFIG QUIET)
if(NOT benchmark_FOUND)
  message(
    FATAL_ERROR
      "crspline's benchmarks need Google Benchmark. Install it (Debian/Ubuntu: apt-get install "
      "libbenchmark-dev; Fedora: dnf install google-benchmark-devel; Homebrew: brew install "
      "google-benchmark; vcpkg: vcpkg install benchmark) or configure with "
      "-DCRSPLINE_BUILD_BENCHMARKS=OFF.")
endif()

find_path(CRSPLINE_BOOST_MATH_INCLUDE_DIR boost/math/interpolators/catmull_rom.hpp)

add_executable(crspline_bench evaluation_bench.cpp)
target_link_libraries(crspline_bench PRIVATE crspline::crspline benchmark::benchmark)
crspline_target_warnings(crspline_bench)

add_executable(crspline_construction_bench construction_bench.cpp)
target_link_libraries(crspline_construction_bench PRIVATE crspline::crspline benchmark::benchmark)
crspline_target_warnings(crspline_construction_bench)

if(CRSPLINE_BOOST_MATH_INCLUDE_DIR)
  foreach(target crspline_bench crspline_construction_bench)
    target_include_directories(${target} SYSTEM PRIVATE "${CRSPLINE_BOOST_MATH_INCLUDE_DIR}")
    target_compile_definitions(${target} PRIVATE CRSPLINE_BENCH_BOOST=1)
  endforeach()
else()
  message(STATUS "crspline: Boost.Math not found, benchmarks run without it")
endif()

add_executable(crspline_rotation_bench rotation_bench.cpp)
target_link_libraries(crspline_rotation_bench PRIVATE crspline::crspline benchmark::benchmark)
crspline_target_warnings(crspline_rotation_bench)

add_executable(crspline_animation_bench animation_bench.cpp)
target_link_libraries(crspline_animation_bench PRIVATE crspline::crspline benchmark::benchmark)
crspline_target_warnings(crspline_animation_bench)

add_executable(crspline_timing_bench timing_bench.cpp)
target_link_libraries(crspline_timing_bench PRIVATE crspline::crspline benchmark::benchmark)
crspline_target_warnings(crspline_timing_bench)

add_executable(crspline_fit_bench fit_bench.cpp)
target_link_libraries(crspline_fit_bench PRIVATE crspline::crspline benchmark::benchmark)
crspline_target_warnings(crspline_fit_bench)

add_executable(crspline_edit_bench edit_bench.cpp)
target_link_libraries(crspline_edit_bench PRIVATE crspline::crspline benchmark::benchmark)
crspline_target_warnings(crspline_edit_bench)

add_executable(crspline_geometry_bench geometry_bench.cpp)
target_link_libraries(crspline_geometry_bench PRIVATE crspline::crspline benchmark::benchmark)
crspline_target_warnings(crspline_geometry_bench)

include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native CRSPLINE_HAS_MARCH_NATIVE)
if(CRSPLINE_HAS_MARCH_NATIVE)
  target_compile_options(crspline_bench PRIVATE -O3 -march=native)
  target_compile_options(crspline_geometry_bench PRIVATE -O3 -march=native)
  target_compile_options(crspline_construction_bench PRIVATE -O3 -march=native)
  target_compile_options(crspline_rotation_bench PRIVATE -O3 -march=native)
  target_compile_options(crspline_edit_bench PRIVATE -O3 -march=native)
  target_compile_options(crspline_animation_bench PRIVATE -O3 -march=native)
  target_compile_options(crspline_timing_bench PRIVATE -O3 -march=native)
  target_compile_options(crspline_fit_bench PRIVATE -O3 -march=native)
endif()

# A smoke run (a handful of iterations each: it checks that every benchmark
# runs, it measures nothing) for CI.
add_custom_target(
  bench_smoke
  COMMAND crspline_bench --benchmark_min_time=0.0001 --benchmark_format=console
  COMMAND crspline_geometry_bench --benchmark_min_time=0.0001 --benchmark_format=console
  COMMAND crspline_construction_bench --benchmark_min_time=0.0001 --benchmark_format=console
  COMMAND crspline_rotation_bench --benchmark_min_time=0.0001 --benchmark_format=console
  COMMAND crspline_edit_bench --benchmark_min_time=0.0001 --benchmark_format=console
  COMMAND crspline_animation_bench --benchmark_min_time=0.0001 --benchmark_format=console
  COMMAND crspline_timing_bench --benchmark_min_time=0.0001 --benchmark_format=console
  COMMAND crspline_fit_bench --benchmark_min_time=0.0001 --benchmark_format=console
  DEPENDS crspline_bench crspline_geometry_bench crspline_construction_bench
          crspline_rotation_bench crspline_edit_bench crspline_animation_bench
          crspline_timing_bench crspline_fit_bench
  USES_TERMINAL)

# For callgrind instruction counts; AVX2 + FMA, which valgrind decodes.
add_executable(crspline_instruction_counts instruction_counts.cpp)
target_link_libraries(crspline_instruction_counts PRIVATE crspline::crspline)
crspline_target_warnings(crspline_instruction_counts)
check_cxx_compiler_flag(-march=x86-64-v3 CRSPLINE_HAS_MARCH_X86_64_V3)
if(CRSPLINE_HAS_MARCH_X86_64_V3)
  target_compile_options(crspline_instruction_counts PRIVATE -O3 -march=x86-64-v3)
endif()
