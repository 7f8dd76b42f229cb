# What libcoil asks of the toolchain, found out rather than assumed, so that
# a consumer's compiler and linker (add_subdirectory, FetchContent) build it
# as they are.  Included by the top-level CMakeLists.txt after project().
# Works with CMake 3.16 (no check_linker_flag, which is 3.18).
#
# Sets:
#   COIL_WARNINGS             compile options for libcoil's own targets
#                             (-Werror / /WX only with COIL_WARNINGS_AS_ERRORS)
#   COIL_SHARED_LINK_OPTIONS  link options of the shared library (the symbol
#                             version script, no undefined symbols) that this
#                             linker accepts
#   COIL_STATIC_LINK_LIBS     what a C program linking libcoil.a needs besides
#                             it: the C++ runtime and libm, where they exist
#   COIL_PC_LIBS_PRIVATE      the same as pkg-config flags (coil.pc)

include(CheckCSourceCompiles)

# ------------------------------------------------------------ warnings
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(COIL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  if(COIL_WARNINGS_AS_ERRORS)
    list(APPEND COIL_WARNINGS -Werror)
  endif()
elseif(MSVC)
  set(COIL_WARNINGS /W4)
  if(COIL_WARNINGS_AS_ERRORS)
    list(APPEND COIL_WARNINGS /WX)
  endif()
else()
  set(COIL_WARNINGS "")
endif()

# ------------------------------------------------------------ linker flags
# coil_linker_accepts(<var> <flag>...): <var> is true when a C program links
# with these flags.  The result is cached under <var>.
function(coil_linker_accepts var)
  if(DEFINED ${var})
    return()
  endif()
  set(CMAKE_REQUIRED_LINK_OPTIONS ${ARGN})
  set(CMAKE_REQUIRED_QUIET ON)
  check_c_source_compiles("int main(void) { return 0; }" ${var})
  if(${var})
    message(STATUS "libcoil: the linker accepts ${ARGN}")
  else()
    message(STATUS "libcoil: the linker does not accept ${ARGN} (left out)")
  endif()
endfunction()

set(COIL_SHARED_LINK_OPTIONS "")
set(COIL_VERSION_SCRIPT ${PROJECT_SOURCE_DIR}/src/api/coil.map)
# The version script tags every export COIL_1 and hides the rest; where the
# linker has no version scripts, hidden visibility (COIL_API) still limits
# the exports to coil_*.
if(NOT WIN32 AND NOT APPLE)
  coil_linker_accepts(COIL_LINKER_HAS_VERSION_SCRIPT "LINKER:--version-script=${COIL_VERSION_SCRIPT}")
  if(COIL_LINKER_HAS_VERSION_SCRIPT)
    list(APPEND COIL_SHARED_LINK_OPTIONS "LINKER:--version-script=${COIL_VERSION_SCRIPT}")
  endif()
  # No undefined symbols in libcoil.so.  Not with clang's sanitizers, whose
  # runtimes are linked into the program and not into shared libraries.
  set(coil_clang_sanitizer OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND (COIL_SANITIZE OR COIL_BUILD_FUZZ))
    set(coil_clang_sanitizer ON)
  endif()
  if(NOT coil_clang_sanitizer)
    coil_linker_accepts(COIL_LINKER_HAS_NO_UNDEFINED "LINKER:--no-undefined")
    if(COIL_LINKER_HAS_NO_UNDEFINED)
      list(APPEND COIL_SHARED_LINK_OPTIONS "LINKER:--no-undefined")
    endif()
  endif()
endif()

# ------------------------------------------------------------ libcoil.a's needs
# The engine is C++: a program linking libcoil.a with a C compiler driver
# needs the C++ runtime, i.e. what the C++ driver links and the C driver does
# not (libstdc++ and libm with g++ or clang++ on libstdc++, libc++ with
# clang++ -stdlib=libc++, nothing with MSVC).  fmt and Eigen are used
# header-only, so nothing else.
set(COIL_STATIC_LINK_LIBS "")
foreach(lib IN LISTS CMAKE_CXX_IMPLICIT_LINK_LIBRARIES)
  # Only plain library names (no paths, no flags), and not the C driver's own.
  if(lib MATCHES "^[A-Za-z0-9_.+-]+$" AND NOT lib MATCHES "^-"
     AND NOT lib IN_LIST CMAKE_C_IMPLICIT_LINK_LIBRARIES
     AND NOT lib IN_LIST COIL_STATIC_LINK_LIBS)
    list(APPEND COIL_STATIC_LINK_LIBS ${lib})
  endif()
endforeach()
# libm, where it is a library of its own (not on macOS or Windows, where the
# C library has it), even if the C++ driver did not name it.
if(NOT "m" IN_LIST COIL_STATIC_LINK_LIBS AND NOT WIN32 AND NOT APPLE)
  if(NOT DEFINED COIL_HAVE_LIBM)
    set(CMAKE_REQUIRED_LIBRARIES m)
    set(CMAKE_REQUIRED_QUIET ON)
    check_c_source_compiles("#include <math.h>
      int main(int argc, char** argv) { (void)argv; return (int)hypot((double)argc, 2.0); }"
      COIL_HAVE_LIBM)
    unset(CMAKE_REQUIRED_LIBRARIES)
  endif()
  if(COIL_HAVE_LIBM)
    list(APPEND COIL_STATIC_LINK_LIBS m)
  endif()
endif()
set(COIL_PC_LIBS_PRIVATE "")
foreach(lib IN LISTS COIL_STATIC_LINK_LIBS)
  string(APPEND COIL_PC_LIBS_PRIVATE " -l${lib}")
endforeach()
string(STRIP "${COIL_PC_LIBS_PRIVATE}" COIL_PC_LIBS_PRIVATE)
message(STATUS "libcoil: libcoil.a needs: ${COIL_STATIC_LINK_LIBS}")
