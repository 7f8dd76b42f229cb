cmake_minimum_required(VERSION 3.16)
project(coil VERSION 1.0.0 LANGUAGES C CXX)

# The ABI major: it is the soname.  Bump it (and the ABI baseline) on any
# incompatible change to include/coil/coil.h; see docs/ABI.md.
set(COIL_ABI_MAJOR 1)

# Tests, benchmarks and examples are built by default only when libcoil is
# the top-level project; a consumer's add_subdirectory or FetchContent gets
# the libraries alone (and needs neither CMocka nor Google Benchmark).
# PROJECT_IS_TOP_LEVEL is CMake 3.21, hence the comparison.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(COIL_IS_TOP_LEVEL ON)
else()
  set(COIL_IS_TOP_LEVEL OFF)
endif()
option(COIL_BUILD_TESTS "Build the CMocka test suite" ${COIL_IS_TOP_LEVEL})
option(COIL_BUILD_BENCH "Build the Google Benchmark programs (not run as tests; needs COIL_BUILD_TESTS)"
  ${COIL_IS_TOP_LEVEL})
option(COIL_BUILD_EXAMPLES "Build the examples" ${COIL_IS_TOP_LEVEL})
option(COIL_BUILD_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; docs/FUZZING.md)" OFF)
option(COIL_WARNINGS_AS_ERRORS "Make compiler warnings in libcoil's own code errors (CI turns this on)"
  OFF)
option(COIL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COIL_COVERAGE "Build with gcov instrumentation (--coverage; scripts/coverage.sh)" OFF)
option(COIL_INSTALL "Add libcoil's install rules (headers, libraries, coil.pc, CMake package)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
# The default build type only for libcoil's own build: a consumer's is its own.
if(COIL_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

include(GNUInstallDirs)

# Header-only use, privately; a parent project that already has the
# targets (its own add_subdirectory of Eigen or fmt) is not asked for them again.
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
if(NOT TARGET fmt::fmt-header-only)
  find_package(fmt REQUIRED)
endif()

# COIL_WARNINGS, the shared library's link options, libcoil.a's link needs.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/CoilToolchain.cmake)

if(COIL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_C_COMPILER_ID MATCHES "Clang")
    # clang links a C program with UBSan's C runtime alone; libcoil is C++,
    # and its vptr and function checks need the C++ one (and libstdc++).
    if(CMAKE_VERSION VERSION_LESS 3.18)
      add_compile_options(-fno-sanitize=vptr,function)
    else()
      add_link_options("$<$<LINK_LANGUAGE:C>:-fsanitize-link-c++-runtime;-lstdc++>")
    endif()
  endif()
endif()
if(COIL_BUILD_FUZZ)
  # Everything built here gets libFuzzer's coverage instrumentation and the
  # sanitizers; only the fuzz targets link libFuzzer's main (tests/fuzz).
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "COIL_BUILD_FUZZ needs clang for C and C++ (libFuzzer): configure with "
      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(COIL_COVERAGE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "COIL_COVERAGE needs gcc or clang (--coverage)")
  endif()
  # Atomic counters: tests/api/test_actor_threads steps actors on four
  # threads, and racing increments leave negative counts that gcovr refuses.
  add_compile_options(--coverage -fprofile-update=atomic)
  add_link_options(--coverage -fprofile-update=atomic)
endif()

file(GLOB_RECURSE COIL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# One object library, linked into both the shared and the static library.
add_library(coil_objects OBJECT ${COIL_SOURCES})
target_include_directories(coil_objects
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# COIL_EXPERIMENTAL_API: the library implements coil/coil_experimental.h.
target_compile_definitions(coil_objects PRIVATE COIL_BUILDING_LIBRARY COIL_EXPERIMENTAL_API
  EIGEN_MPL2_ONLY EIGEN_NO_DEBUG)
target_compile_options(coil_objects PRIVATE ${COIL_WARNINGS})
target_link_libraries(coil_objects PRIVATE Eigen3::Eigen fmt::fmt-header-only)
set_target_properties(coil_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_library(coil SHARED $<TARGET_OBJECTS:coil_objects>)
target_include_directories(coil PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(coil PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${COIL_ABI_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  LINKER_LANGUAGE CXX)
target_link_options(coil PRIVATE ${COIL_SHARED_LINK_OPTIONS})
set_property(TARGET coil APPEND PROPERTY LINK_DEPENDS ${COIL_VERSION_SCRIPT})

add_library(coil_static STATIC $<TARGET_OBJECTS:coil_objects>)
target_include_directories(coil_static PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(coil_static INTERFACE COIL_STATIC_DEFINE)
# LINKER_LANGUAGE CXX: a consumer that has C++ enabled links with the C++
# driver (exported as IMPORTED_LINK_INTERFACE_LANGUAGES); one that has not
# still gets the C++ runtime from COIL_STATIC_LINK_LIBS (cmake/CoilToolchain.cmake).
set_target_properties(coil_static PROPERTIES OUTPUT_NAME coil LINKER_LANGUAGE CXX)
target_link_libraries(coil_static INTERFACE ${COIL_STATIC_LINK_LIBS})

add_library(coil::coil ALIAS coil)
add_library(coil::coil_static ALIAS coil_static)

# ------------------------------------------------------------------ install
# Headers (the whole include/coil directory: coil.h, and coil.hpp when it
# exists), libcoil.so.<ABI major> with its symlinks, libcoil.a, coil.pc and
# the CMake package coil (targets coil::coil and coil::coil_static).
if(COIL_INSTALL)
  include(CMakePackageConfigHelpers)
  set(COIL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/coil CACHE STRING
    "Where the CMake package files go, relative to the prefix")
  set(COIL_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig CACHE STRING
    "Where coil.pc goes, relative to the prefix")

  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/coil
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    COMPONENT coil_development
    FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
  install(TARGETS coil coil_static EXPORT coilTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT coil_runtime
      NAMELINK_COMPONENT coil_development
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT coil_development
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT coil_runtime)
  install(EXPORT coilTargets
    NAMESPACE coil::
    DESTINATION ${COIL_INSTALL_CMAKEDIR}
    COMPONENT coil_development)
  configure_package_config_file(
    ${CMAKE_CURRENT_SOURCE_DIR}/cmake/coilConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/coilConfig.cmake
    INSTALL_DESTINATION ${COIL_INSTALL_CMAKEDIR})
  write_basic_package_version_file(
    ${CMAKE_CURRENT_BINARY_DIR}/coilConfigVersion.cmake
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMajorVersion)
  install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/coilConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/coilConfigVersion.cmake
    DESTINATION ${COIL_INSTALL_CMAKEDIR}
    COMPONENT coil_development)

  # coil.pc is written at install time, so that its prefix is the one installed
  # to (`cmake --install build --prefix <dir>` included).  Configuring leaves
  # the prefix as @CMAKE_INSTALL_PREFIX@ for the install step to fill in.
  set(COIL_PC_PREFIX "@CMAKE_INSTALL_PREFIX@")
  foreach(dir LIBDIR INCLUDEDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
      set(COIL_PC_${dir} "${CMAKE_INSTALL_${dir}}")
    else()
      set(COIL_PC_${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
    endif()
  endforeach()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/pkgconfig/coil.pc.in
    ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/coil.pc.at-install @ONLY)
  install(CODE "configure_file(\"${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/coil.pc.at-install\"
    \"${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/coil.pc\" @ONLY)"
    COMPONENT coil_development)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/coil.pc
    DESTINATION ${COIL_INSTALL_PKGCONFIGDIR}
    COMPONENT coil_development)
endif()

if(COIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COIL_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(COIL_BUILD_EXAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()

# ------------------------------------------------------------------ the coil command
# tools/coil (docs/TOOL.md): learn from recordings, print and explain models,
# write HTML reports.  It needs CLI11 (Debian: libcli11-dev, header-only), so
# it is built by default only in libcoil's own build and only when CLI11 is
# there: a consumer's add_subdirectory or FetchContent never looks for it.
# Installed with the library (component coil_tools) by `cmake --install`.
set(COIL_TOOLS_DEFAULT OFF)
if(COIL_IS_TOP_LEVEL)
  find_package(CLI11 2.1 CONFIG QUIET)
  if(CLI11_FOUND)
    set(COIL_TOOLS_DEFAULT ON)
  endif()
endif()
option(COIL_BUILD_TOOLS "Build the coil command (tools/coil; needs CLI11)" ${COIL_TOOLS_DEFAULT})
if(COIL_BUILD_TOOLS)
  add_subdirectory(tools/coil)
endif()
