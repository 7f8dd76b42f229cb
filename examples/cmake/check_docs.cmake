# Checks that the code and output the documents show are the examples' own.
#
#   cmake -DROOT=<the repository> -P check_docs.cmake
#
# A fenced block in README.md or docs/*.md preceded by the line
#
#   <!-- same as examples/readme/main.c examples/minimal-c/expected.txt -->
#
# must hold exactly the text of each file named (paths from the
# repository's root), so the README's code is the example that is built and
# run, and the output it shows is the expected output the example is
# compared with (example_readme and the others).  The markers that must
# exist are listed below, so deleting one fails too.
cmake_minimum_required(VERSION 3.16)
set(required
  "README.md|examples/readme/main.c"
  "README.md|examples/readme/expected.txt"
  "docs/BINDINGS.md|examples/minimal-c/expected.txt")

if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_docs.cmake: -DROOT= is missing")
endif()
set(marker "<!-- same as ")
string(LENGTH "${marker}" marker_length)
set(fence "```")
set(failures "")
set(found "")
file(GLOB docs RELATIVE ${ROOT} ${ROOT}/README.md ${ROOT}/docs/*.md)
foreach(doc IN LISTS docs)
  file(READ ${ROOT}/${doc} rest)
  while(TRUE)
    string(FIND "${rest}" "${marker}" at)
    if(at EQUAL -1)
      break()
    endif()
    math(EXPR at "${at} + ${marker_length}")
    string(SUBSTRING "${rest}" ${at} -1 rest)
    string(FIND "${rest}" " -->\n" end)
    if(end EQUAL -1)
      string(APPEND failures "${doc}: a '${marker}' line without ' -->' at its end\n")
      break()
    endif()
    string(SUBSTRING "${rest}" 0 ${end} paths)
    math(EXPR end "${end} + 5")
    string(SUBSTRING "${rest}" ${end} -1 rest)
    # The next line opens the block; the block ends at a line that starts with the fence.
    string(FIND "${rest}" "${fence}" open)
    string(FIND "${rest}" "\n" open_end)
    if(NOT open EQUAL 0 OR open_end EQUAL -1)
      string(APPEND failures "${doc}: '${marker}${paths} -->' is not followed by a ${fence} block\n")
      continue()
    endif()
    math(EXPR open_end "${open_end} + 1")
    string(SUBSTRING "${rest}" ${open_end} -1 rest)
    string(FIND "${rest}" "\n${fence}" close)
    if(close EQUAL -1)
      string(APPEND failures "${doc}: the block after '${marker}${paths} -->' is not closed\n")
      break()
    endif()
    math(EXPR close "${close} + 1")
    string(SUBSTRING "${rest}" 0 ${close} block)
    string(SUBSTRING "${rest}" ${close} -1 rest)
    string(REPLACE " " ";" paths "${paths}")
    foreach(path IN LISTS paths)
      list(APPEND found "${doc}|${path}")
      if(NOT EXISTS ${ROOT}/${path})
        string(APPEND failures "${doc}: the block said to be ${path}: no such file\n")
        continue()
      endif()
      file(READ ${ROOT}/${path} want)
      if(NOT block STREQUAL want)
        # The difference goes straight to the test's output (message() would rewrap it).
        set(shown ${CMAKE_CURRENT_BINARY_DIR}/check_docs.block)
        file(WRITE ${shown} "${block}")
        find_program(COIL_DIFF diff)
        if(COIL_DIFF)
          execute_process(COMMAND ${COIL_DIFF} -u --label "${path}" --label "the block in ${doc}"
            ${ROOT}/${path} ${shown})
        endif()
        string(APPEND failures "${doc}: the block said to be ${path} differs from it "
          "(- the file, + the document)\n")
      else()
        message(STATUS "${doc}: the block is ${path}")
      endif()
    endforeach()
  endwhile()
endforeach()
foreach(pair IN LISTS required)
  if(NOT pair IN_LIST found)
    string(REPLACE "|" ": no block marked as " pair "${pair}")
    string(APPEND failures "${pair}\n")
  endif()
endforeach()
if(NOT failures STREQUAL "")
  message(FATAL_ERROR "${failures}")
endif()
