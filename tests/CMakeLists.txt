# CMocka is looked for only here, i.e. only with COIL_BUILD_TESTS.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(CMOCKA QUIET IMPORTED_TARGET cmocka)
endif()
if(NOT TARGET PkgConfig::CMOCKA)
  message(FATAL_ERROR "libcoil's tests need CMocka, found through pkg-config (Debian: "
    "libcmocka-dev and pkg-config; scripts/setup-debian.sh installs them).  Or configure "
    "with -DCOIL_BUILD_TESTS=OFF to build the libraries alone.")
endif()

# Unit tests of one stage reach into src/ and link the static library;
# tests of the public API use only include/ and link the shared library.
function(coil_unit_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE coil_static PkgConfig::CMOCKA Eigen3::Eigen fmt::fmt-header-only)
  target_compile_options(${name} PRIVATE ${COIL_WARNINGS})
  # The internals include coil/coil_experimental.h (src/engine/params.hpp).
  target_compile_definitions(${name} PRIVATE COIL_EXPERIMENTAL_API)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

function(coil_api_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE coil PkgConfig::CMOCKA m)
  target_compile_options(${name} PRIVATE ${COIL_WARNINGS})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

file(GLOB COIL_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${COIL_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  coil_unit_test(unit_${name} ${src})
endforeach()

file(GLOB COIL_API_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/test_*.c)
foreach(src ${COIL_API_TESTS})
  get_filename_component(name ${src} NAME_WE)
  coil_api_test(api_${name} ${src})
endforeach()

if(COIL_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The public header on its own, and what the shared library exports.
add_subdirectory(header)

# The C++ facade's tests (with and without exceptions), when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/CMakeLists.txt)
  add_subdirectory(cpp)
endif()

# --- One model, many actors (docs/ACTORS.md) ---------------------------
# The threaded test needs the platform's threads.
if(TARGET api_test_actor_threads)
  find_package(Threads REQUIRED)
  target_link_libraries(api_test_actor_threads PRIVATE Threads::Threads)
endif()
