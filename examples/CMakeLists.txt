# One subdirectory per example built in the libcoil tree.
foreach(example arena minimal-c minimal-cpp readme)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}/CMakeLists.txt)
    add_subdirectory(${example})
  endif()
endforeach()

# Examples that prove themselves: each one runs with the library's defaults
# and what it prints (its learned policy) must be its expected.txt exactly
# (cmake/run_and_compare.cmake shows the difference).  .ci/steps/50-examples.sh
# does the same against the installed library, and scripts/check-install.sh
# for the README's example.
if(NOT COIL_BUILD_TESTS)
  return()
endif()
set(compare ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_and_compare.cmake)
set(demo ${CMAKE_CURRENT_SOURCE_DIR}/demo/task1_demo.txt)
foreach(example readme minimal-c minimal-cpp)
  string(REPLACE "-" "_" name ${example})
  set(target coil_${name})
  if(example STREQUAL readme)
    set(target coil_readme_example)
  endif()
  add_test(NAME example_${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${target}>
            -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/${example}/expected.txt
            -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/${example}.out -P ${compare})
endforeach()

# The Python and Lua examples load the library built here.  Not in a
# sanitizer build: an uninstrumented interpreter cannot load an
# AddressSanitizer library (CI runs them against the default build, and
# again in .ci/steps/50-examples.sh).
find_program(COIL_PYTHON3 python3)
find_program(COIL_LUAJIT luajit)
if(COIL_PYTHON3 AND NOT COIL_SANITIZE)
  add_test(NAME example_python
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${COIL_PYTHON3}
            -DARGUMENT=${CMAKE_CURRENT_SOURCE_DIR}/python/task1.py
            -DCOIL_LIBRARY=$<TARGET_FILE:coil>
            -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/python/expected.txt
            -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/python.out -P ${compare})
  set_tests_properties(example_python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${coil_SOURCE_DIR}/bindings/python;PYTHONDONTWRITEBYTECODE=1")
endif()
if(COIL_LUAJIT AND NOT COIL_SANITIZE)
  add_test(NAME example_lua
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${COIL_LUAJIT}
            -DARGUMENT=${CMAKE_CURRENT_SOURCE_DIR}/lua/task1.lua
            -DCOIL_LIBRARY=$<TARGET_FILE:coil>
            -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/lua/expected.txt
            -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/lua.out -P ${compare})
  set_tests_properties(example_lua PROPERTIES ENVIRONMENT
    "LUA_PATH=${coil_SOURCE_DIR}/bindings/lua/?.lua\;\;")
endif()

# The demonstration file is what its generator writes.
if(COIL_PYTHON3)
  add_test(NAME example_demo_generator
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${COIL_PYTHON3}
            -DARGUMENT=${CMAKE_CURRENT_SOURCE_DIR}/demo/make_task1_demo.py
            -DEXPECTED=${demo} -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/task1_demo.txt -P ${compare})
  set_tests_properties(example_demo_generator PROPERTIES ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endif()

# The README's code and output blocks, and docs/BINDINGS.md's, are the
# examples' files (cmake/check_docs.cmake).
add_test(NAME example_docs
  COMMAND ${CMAKE_COMMAND} -DROOT=${coil_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_docs.cmake)
