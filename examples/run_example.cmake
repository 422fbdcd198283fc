# Runs COMMAND (a ;-list), optionally with STDIN as its input, and checks that
# it exits with EXIT and that its output (stdout, then stderr) matches EXPECT.
if(STDIN)
  set(input INPUT_FILE ${STDIN})
endif()
execute_process(
  COMMAND ${COMMAND} ${input}
  RESULT_VARIABLE code
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT "${code}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit code ${code}, expected ${EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "output does not match '${EXPECT}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
