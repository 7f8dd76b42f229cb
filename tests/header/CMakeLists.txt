# The public surface on its own:
#  - every public header compiles alone, twice included, as C99 (.h only) and
#    as C++17, with -Wall -Wextra -pedantic -Werror, under gcc and clang
#    (whichever are installed), whatever compiler builds the library;
#    (coil_experimental.h with COIL_EXPERIMENTAL_API defined, and it must
#    refuse to compile without);
#  - the shared library exports only coil_* symbols, its soname is
#    libcoil.so.<ABI major>, and every function the headers declare is there.

file(GLOB COIL_PUBLIC_HEADERS CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/include/coil/*.h ${PROJECT_SOURCE_DIR}/include/coil/*.hpp)

find_program(COIL_HEADER_GCC NAMES gcc)
find_program(COIL_HEADER_GXX NAMES g++)
find_program(COIL_HEADER_CLANG NAMES clang)
find_program(COIL_HEADER_CLANGXX NAMES clang++)

set(COIL_HEADER_C_FLAGS -std=c99 -Wall -Wextra -pedantic -Werror -Wshadow -Wstrict-prototypes)
set(COIL_HEADER_CXX_FLAGS -std=c++17 -Wall -Wextra -pedantic -Werror -Wshadow)

# One test: compile `tu` (a file that includes only `header`) with `compiler`.
function(coil_header_test name compiler tu)
  add_test(NAME ${name}
    COMMAND ${compiler} ${ARGN} -I${PROJECT_SOURCE_DIR}/include -fsyntax-only ${tu})
endfunction()

foreach(header ${COIL_PUBLIC_HEADERS})
  get_filename_component(base ${header} NAME)
  string(MAKE_C_IDENTIFIER ${base} id)
  set(include_line "#include <coil/${base}>\n")
  # Twice: the include guard must hold.
  set(body "/* Generated: ${base} on its own. */\n${include_line}${include_line}")
  set(body "${body}int coil_header_test_anchor(void);\nint coil_header_test_anchor(void) { return 0; }\n")
  set(c_tu ${CMAKE_CURRENT_BINARY_DIR}/alone_${id}.c)
  set(cxx_tu ${CMAKE_CURRENT_BINARY_DIR}/alone_${id}.cpp)
  file(WRITE ${c_tu} "${body}")
  file(WRITE ${cxx_tu} "${body}")
  string(REGEX MATCH "\\.h$" is_c_header ${base})
  # The experimental header is fenced: it compiles only when asked for.
  set(fence "")
  if(base STREQUAL "coil_experimental.h")
    set(fence -DCOIL_EXPERIMENTAL_API)
    if(COIL_HEADER_GCC)
      add_test(NAME header_${id}_needs_the_macro
        COMMAND ${COIL_HEADER_GCC} -std=c99 -I${PROJECT_SOURCE_DIR}/include -fsyntax-only ${c_tu})
      set_tests_properties(header_${id}_needs_the_macro PROPERTIES WILL_FAIL ON)
    endif()
  endif()
  if(is_c_header)
    if(COIL_HEADER_GCC)
      coil_header_test(header_${id}_c99_gcc ${COIL_HEADER_GCC} ${c_tu} ${COIL_HEADER_C_FLAGS} ${fence})
      coil_header_test(header_${id}_c99_gcc_static ${COIL_HEADER_GCC} ${c_tu}
        ${COIL_HEADER_C_FLAGS} -DCOIL_STATIC_DEFINE ${fence})
    endif()
    if(COIL_HEADER_CLANG)
      coil_header_test(header_${id}_c99_clang ${COIL_HEADER_CLANG} ${c_tu} ${COIL_HEADER_C_FLAGS} ${fence})
    endif()
  endif()
  if(COIL_HEADER_GXX)
    coil_header_test(header_${id}_cxx17_gxx ${COIL_HEADER_GXX} ${cxx_tu} ${COIL_HEADER_CXX_FLAGS} ${fence})
  endif()
  if(COIL_HEADER_CLANGXX)
    coil_header_test(header_${id}_cxx17_clangxx ${COIL_HEADER_CLANGXX} ${cxx_tu}
      ${COIL_HEADER_CXX_FLAGS} ${fence})
  endif()
endforeach()

find_program(COIL_BASH NAMES bash)
if(COIL_BASH AND CMAKE_NM AND CMAKE_OBJDUMP)
  add_test(NAME header_exports_only_coil
    COMMAND ${COIL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh only
      ${CMAKE_NM} ${CMAKE_OBJDUMP} $<TARGET_FILE:coil> libcoil.so.${COIL_ABI_MAJOR}
      ${PROJECT_SOURCE_DIR}/include/coil/coil.h)
  add_test(NAME header_exports_complete
    COMMAND ${COIL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh complete
      ${CMAKE_NM} ${CMAKE_OBJDUMP} $<TARGET_FILE:coil> libcoil.so.${COIL_ABI_MAJOR}
      ${PROJECT_SOURCE_DIR}/include/coil/coil.h)
  # Exported too, though outside the ABI baseline (abi/abi.sh).
  add_test(NAME header_exports_complete_experimental
    COMMAND ${COIL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh complete
      ${CMAKE_NM} ${CMAKE_OBJDUMP} $<TARGET_FILE:coil> libcoil.so.${COIL_ABI_MAJOR}
      ${PROJECT_SOURCE_DIR}/include/coil/coil_experimental.h)
endif()
