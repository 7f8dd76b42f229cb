# Tests of the C++ facade: one source, built with and without exceptions,
# and linked statically.
# Inside the libcoil tree (add_subdirectory(cpp) from tests/) it links the
# coil target; on its own it tests an installed libcoil:
#   cmake -S tests/cpp -B build/cpp -DCMAKE_PREFIX_PATH=<prefix> && ctest
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(coil_cpp_tests LANGUAGES CXX)
  find_package(coil 1 CONFIG REQUIRED)
  enable_testing()
  set(COIL_CPP_TEST_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Werror)
else()
  set(COIL_CPP_TEST_WARNINGS ${COIL_WARNINGS})
endif()

get_filename_component(COIL_CPP_TEST_DEMO
  ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/demo/task1_demo.txt ABSOLUTE)

# static: libcoil.a linked into the test, so that the facade's inline code
# and the library's C++ internals share one program (no symbol may clash).
foreach(variant exceptions no_exceptions static)
  set(t cpp_test_facade_${variant})
  add_executable(${t} test_facade.cpp)
  set_target_properties(${t} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF)
  if(variant STREQUAL static)
    target_link_libraries(${t} PRIVATE coil::coil_static)
  else()
    target_link_libraries(${t} PRIVATE coil::coil)
  endif()
  target_compile_options(${t} PRIVATE ${COIL_CPP_TEST_WARNINGS})
  target_compile_definitions(${t} PRIVATE COIL_TEST_DEMO="${COIL_CPP_TEST_DEMO}")
  if(variant STREQUAL no_exceptions)
    target_compile_options(${t} PRIVATE -fno-exceptions)
    target_compile_definitions(${t} PRIVATE COIL_TEST_NO_EXCEPTIONS)
  endif()
  add_test(NAME ${t} COMMAND ${t})
endforeach()
