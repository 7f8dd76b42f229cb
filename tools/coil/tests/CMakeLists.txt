# The coil command's tests: make_fixtures writes small models and recordings
# through the public API, then run_tool_tests.sh runs `coil` on them and on
# broken copies, checking outputs, messages and exit codes.
add_executable(coil_tool_fixtures make_fixtures.c)
target_link_libraries(coil_tool_fixtures PRIVATE coil_static)
target_compile_options(coil_tool_fixtures PRIVATE ${COIL_WARNINGS})

find_program(COIL_BASH bash)
if(COIL_BASH)
  add_test(NAME tool_coil
    COMMAND ${COIL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_tool_tests.sh $<TARGET_FILE:coil_tool>
            $<TARGET_FILE:coil_tool_fixtures> ${CMAKE_CURRENT_BINARY_DIR}/work)
endif()
