# The coil command (docs/TOOL.md).  Included by the top-level CMakeLists.txt
# when COIL_BUILD_TOOLS is on.
find_package(CLI11 2.1 CONFIG REQUIRED)

# The report page's HTML, CSS and JS, compiled in.
set(COIL_TOOL_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/report/page.html
  ${CMAKE_CURRENT_SOURCE_DIR}/report/page.css ${CMAKE_CURRENT_SOURCE_DIR}/report/page.js)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.hpp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${COIL_TOOL_ASSETS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the coil report page")

file(GLOB COIL_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(coil_tool ${COIL_TOOL_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.hpp)
target_include_directories(coil_tool PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The static library: the installed command then runs wherever it is copied,
# with no run path to libcoil.so.  It uses the public API only.
target_link_libraries(coil_tool PRIVATE coil_static CLI11::CLI11 fmt::fmt-header-only)
target_compile_options(coil_tool PRIVATE ${COIL_WARNINGS})
set_target_properties(coil_tool PROPERTIES OUTPUT_NAME coil)

if(COIL_INSTALL)
  install(TARGETS coil_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT coil_tools)
endif()

if(COIL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
