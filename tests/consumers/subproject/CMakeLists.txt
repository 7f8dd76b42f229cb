# A project that builds libcoil as part of itself, as a consumer would:
#
#   cmake -S tests/consumers/subproject -B <dir> -DCOIL_CONSUMER_MODE=subdirectory \
#         -DCOIL_SOURCE_DIR=<libcoil source tree>
#   cmake -S tests/consumers/subproject -B <dir> -DCOIL_CONSUMER_MODE=fetchcontent \
#         -DCOIL_URL=file:///path/to/libcoil.tar.gz [-DCOIL_URL_HASH=SHA256=...]
#
# It is C only, links coil::coil and coil::coil_static into one program
# each, and registers the two as its only tests.  .ci/steps/45-subproject-consumers.sh
# configures it where CMocka and Google Benchmark cannot be found, and checks
# that libcoil added no test, benchmark or example target of its own.
cmake_minimum_required(VERSION 3.16)
project(coil_subproject_consumer LANGUAGES C)

set(COIL_CONSUMER_MODE "subdirectory" CACHE STRING "How libcoil comes in: subdirectory or fetchcontent")
set(COIL_SOURCE_DIR "" CACHE PATH "libcoil's source tree (subdirectory)")
set(COIL_URL "" CACHE STRING "An archive of libcoil's source tree (fetchcontent)")
set(COIL_URL_HASH "" CACHE STRING "Its hash, e.g. SHA256=... (fetchcontent, optional)")

if(COIL_CONSUMER_MODE STREQUAL "subdirectory")
  if(NOT EXISTS "${COIL_SOURCE_DIR}/CMakeLists.txt")
    message(FATAL_ERROR "COIL_SOURCE_DIR (${COIL_SOURCE_DIR}) is not libcoil's source tree")
  endif()
  add_subdirectory("${COIL_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/libcoil")
elseif(COIL_CONSUMER_MODE STREQUAL "fetchcontent")
  if(POLICY CMP0135)
    cmake_policy(SET CMP0135 NEW)  # extracted files get the extraction time
  endif()
  include(FetchContent)
  set(hash_args "")
  if(COIL_URL_HASH)
    set(hash_args URL_HASH "${COIL_URL_HASH}")
  endif()
  FetchContent_Declare(coil URL "${COIL_URL}" ${hash_args})
  FetchContent_MakeAvailable(coil)
else()
  message(FATAL_ERROR "COIL_CONSUMER_MODE is '${COIL_CONSUMER_MODE}' (subdirectory or fetchcontent)")
endif()

enable_testing()
foreach(variant shared static)
  add_executable(consumer_${variant} main.c)
  set_target_properties(consumer_${variant} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
  if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(consumer_${variant} PRIVATE -Wall -Wextra -pedantic -Werror)
  endif()
  add_test(NAME consumer_${variant} COMMAND consumer_${variant})
endforeach()
target_link_libraries(consumer_shared PRIVATE coil::coil)
target_link_libraries(consumer_static PRIVATE coil::coil_static)
