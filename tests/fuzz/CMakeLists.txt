# The fuzz target. CRSPLINE_BUILD_FUZZERS (Clang: libFuzzer with ASan and
# UBSan) builds crspline_fuzzer for exploring; every build with the tests
# replays the committed corpus through the same target as a regression test.

find_path(CRSPLINE_FUZZED_DATA_PROVIDER_DIR fuzzer/FuzzedDataProvider.h
          HINTS /usr/lib/llvm-14/lib/clang/14.0.6/include /usr/lib/llvm-15/lib/clang/15.0.7/include)
if(NOT CRSPLINE_FUZZED_DATA_PROVIDER_DIR)
  message(STATUS "crspline: fuzzer/FuzzedDataProvider.h not found (Clang's headers), no fuzz tests")
  return()
endif()

# Only this one header: the directory that holds it also holds Clang's own
# builtin headers, which GCC must not see.
configure_file(${CRSPLINE_FUZZED_DATA_PROVIDER_DIR}/fuzzer/FuzzedDataProvider.h
               ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzer/FuzzedDataProvider.h COPYONLY)
file(GLOB corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
add_executable(crspline_fuzz_replay curve_fuzzer.cpp replay_main.cpp)
target_link_libraries(crspline_fuzz_replay PRIVATE crspline::crspline)
target_include_directories(crspline_fuzz_replay SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
crspline_target_warnings(crspline_fuzz_replay)
add_test(NAME fuzz_corpus_replay COMMAND crspline_fuzz_replay ${corpus})

if(CRSPLINE_BUILD_FUZZERS)
  add_executable(crspline_fuzzer curve_fuzzer.cpp)
  target_link_libraries(crspline_fuzzer PRIVATE crspline::crspline)
  target_compile_options(crspline_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined
                                                 -fno-sanitize-recover=all)
  target_link_options(crspline_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  crspline_target_warnings(crspline_fuzzer)
endif()
