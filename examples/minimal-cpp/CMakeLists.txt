cmake_minimum_required(VERSION 3.16)
project(coil_minimal_cpp LANGUAGES CXX)

# Inside the libcoil tree the target exists; on its own it finds the
# installed package (cmake -DCMAKE_PREFIX_PATH=<prefix>).
if(NOT TARGET coil::coil)
  find_package(coil 1 CONFIG REQUIRED)
endif()

add_executable(coil_minimal_cpp main.cpp)
set_target_properties(coil_minimal_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
option(COIL_EXAMPLE_STATIC "Link libcoil.a (coil::coil_static) instead of libcoil.so" OFF)
if(COIL_EXAMPLE_STATIC)
  target_link_libraries(coil_minimal_cpp PRIVATE coil::coil_static)
else()
  target_link_libraries(coil_minimal_cpp PRIVATE coil::coil)
endif()
target_compile_definitions(coil_minimal_cpp PRIVATE
  TASK1_DEMO="${CMAKE_CURRENT_SOURCE_DIR}/../demo/task1_demo.txt")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(coil_minimal_cpp PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
endif()
