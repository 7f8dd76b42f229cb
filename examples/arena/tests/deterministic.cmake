# Runs coil-arena twice with the same seed, each in its own directory with
# the same relative file names, and fails unless both outputs (tables,
# traces, JSON and SVG) are byte-identical.  -DARENA=<exe> -DOUT=<dir>
# [-DEXTRA=<more options, ;-separated>]
foreach(run a b)
  file(MAKE_DIRECTORY ${OUT}/${run})
  execute_process(
    COMMAND ${ARENA} --trials 1 --seed 3 --no-progress --trace-all --json-out run.json
            --svg run.svg ${EXTRA}
    WORKING_DIRECTORY ${OUT}/${run}
    OUTPUT_FILE ${OUT}/${run}/run.txt
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "coil-arena run ${run} failed: ${rc}")
  endif()
endforeach()
foreach(file run.txt run.json run.svg)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a/${file} ${OUT}/b/${file}
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "two runs with the same seed differ in ${file}")
  endif()
endforeach()
message(STATUS "two runs with the same seed gave byte-identical output")
