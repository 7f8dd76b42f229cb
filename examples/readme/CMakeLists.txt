cmake_minimum_required(VERSION 3.16)
project(coil_readme_example LANGUAGES C)

# The README's example (README.md shows main.c and expected.txt; the test
# example_docs checks that it shows them as they are).

# Inside the libcoil tree the target exists; on its own it finds the
# installed package (cmake -DCMAKE_PREFIX_PATH=<prefix>).
if(NOT TARGET coil::coil)
  find_package(coil 1 CONFIG REQUIRED)
endif()

add_executable(coil_readme_example main.c)
set_target_properties(coil_readme_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
option(COIL_EXAMPLE_STATIC "Link libcoil.a (coil::coil_static) instead of libcoil.so" OFF)
if(COIL_EXAMPLE_STATIC)
  target_link_libraries(coil_readme_example PRIVATE coil::coil_static)
else()
  target_link_libraries(coil_readme_example PRIVATE coil::coil)
endif()
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(coil_readme_example PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
endif()
