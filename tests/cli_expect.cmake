# Runs the roughcool executable with ARGS (a ;-list) and checks its exit code equals EXPECT.
# Usage: cmake -DEXE=... -DARGS="a;b" -DEXPECT=2 -P cli_expect.cmake
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT)
  message(FATAL_ERROR "roughcool ${ARGS}: exit code ${rc}, expected ${EXPECT}\nstdout: ${out}\nstderr: ${err}")
endif()
if(EXPECT EQUAL 2 AND NOT err MATCHES "roughcool: error:")
  message(FATAL_ERROR "roughcool ${ARGS}: no one-line error message on stderr: ${err}")
endif()
