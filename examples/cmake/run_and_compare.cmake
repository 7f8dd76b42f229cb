# Runs a program and compares what it prints (stdout) with an expected-output
# file, byte for byte; fails with the difference shown.  The examples' ctest
# tests (examples/CMakeLists.txt) run it:
#
#   cmake -DPROGRAM=<program> [-DARGUMENT=<one argument>] -DEXPECTED=<file>
#         -DACTUAL=<file the output is written to>
#         [-DCOIL_LIBRARY=<libcoil.so for the Python and Lua bindings>]
#         -P run_and_compare.cmake
cmake_minimum_required(VERSION 3.16)
foreach(var PROGRAM EXPECTED ACTUAL)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_and_compare.cmake: -D${var}= is missing")
  endif()
endforeach()
if(DEFINED COIL_LIBRARY)
  set(ENV{COIL_LIBRARY} "${COIL_LIBRARY}")
endif()
execute_process(COMMAND ${PROGRAM} ${ARGUMENT}
  OUTPUT_FILE ${ACTUAL} ERROR_VARIABLE errors RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} ${ARGUMENT} failed (${status}):\n${errors}")
endif()
if(NOT errors STREQUAL "")
  message(STATUS "${PROGRAM} wrote on stderr:\n${errors}")
endif()
file(READ ${EXPECTED} want)
file(READ ${ACTUAL} got)
if(NOT got STREQUAL want)
  # The difference goes straight to the test's output (message() would rewrap it).
  find_program(COIL_DIFF diff)
  if(COIL_DIFF)
    execute_process(COMMAND ${COIL_DIFF} -u --label "${EXPECTED} (expected)"
      --label "${ACTUAL} (printed)" ${EXPECTED} ${ACTUAL})
  else()
    execute_process(COMMAND ${CMAKE_COMMAND} -E echo "expected (${EXPECTED}):")
    execute_process(COMMAND ${CMAKE_COMMAND} -E cat ${EXPECTED})
    execute_process(COMMAND ${CMAKE_COMMAND} -E echo "printed (${ACTUAL}):")
    execute_process(COMMAND ${CMAKE_COMMAND} -E cat ${ACTUAL})
  endif()
  message(FATAL_ERROR "${PROGRAM} ${ARGUMENT} printed other lines than ${EXPECTED} "
    "(the difference above: - expected, + printed)")
endif()
message(STATUS "${ACTUAL}: the same lines as ${EXPECTED}")
