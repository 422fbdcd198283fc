# Compiles and runs the consumer with the flags `pkg-config --cflags crspline`
# gives for the installed prefix: the path of builds without CMake.
set(ENV{PKG_CONFIG_PATH} "${PREFIX}/share/pkgconfig")
execute_process(COMMAND pkg-config --cflags crspline OUTPUT_VARIABLE flags
                RESULT_VARIABLE code OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags crspline failed (${code})")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
execute_process(COMMAND ${CXX} -std=c++20 ${flags} ${SOURCE} -o ${OUTPUT} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "compiling with pkg-config's flags failed (${code}): ${flags}")
endif()
execute_process(COMMAND ${OUTPUT} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the pkg-config consumer failed (${code})")
endif()
