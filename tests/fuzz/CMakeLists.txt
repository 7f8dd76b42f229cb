# libFuzzer targets (docs/FUZZING.md), built with -DCOIL_BUILD_FUZZ=ON and
# clang; the top-level CMakeLists.txt instruments the whole build with
# -fsanitize=fuzzer-no-link,address,undefined.
#
# A target is one fuzz_<name>.cpp defining LLVMFuzzerTestOneInput, linked
# with libcoil.a, with its seed corpus in corpus/fuzz_<name>/.  Adding one
# (a parser of model files or recordings, say) is adding the file, its
# corpus directory and a line below; .ci/steps/70-fuzz.sh runs every target
# listed in <build>/tests/fuzz/fuzz-targets.txt.

set(COIL_FUZZ_TARGETS "")

# coil_fuzz_target(<name> <sources>...)
function(coil_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE coil_static)
  target_compile_options(${name} PRIVATE ${COIL_WARNINGS})
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(COIL_FUZZ_TARGETS ${COIL_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

coil_fuzz_target(fuzz_calls fuzz_calls.cpp)
coil_fuzz_target(fuzz_setup fuzz_setup.cpp)
coil_fuzz_target(fuzz_load fuzz_load.cpp)
coil_fuzz_target(fuzz_recording fuzz_recording.cpp)
# Shared models and actors (docs/ACTORS.md); its seeds are hand-made
# (docs/FUZZING.md), not written by make_seeds.
coil_fuzz_target(fuzz_actors fuzz_actors.cpp)

# The seed writer: an ordinary program (libFuzzer's main is not linked).
add_executable(coil_fuzz_seeds make_seeds.cpp)
target_compile_options(coil_fuzz_seeds PRIVATE ${COIL_WARNINGS})
set_target_properties(coil_fuzz_seeds PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

# fuzz_load's seeds are real model files: this writer links the library
# (docs/FUZZING.md "The seed corpus").
add_executable(coil_fuzz_model_seeds make_model_seeds.cpp)
target_link_libraries(coil_fuzz_model_seeds PRIVATE coil_static)
target_compile_options(coil_fuzz_model_seeds PRIVATE ${COIL_WARNINGS})
set_target_properties(coil_fuzz_model_seeds PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

# fuzz_recording's seeds are text written by hand (no library), so CI
# compares them with this writer's output as it does make_seeds'.
add_executable(coil_fuzz_recording_seeds make_recording_seeds.cpp)
target_compile_options(coil_fuzz_recording_seeds PRIVATE ${COIL_WARNINGS})
set_target_properties(coil_fuzz_recording_seeds PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

add_custom_target(coil_fuzz DEPENDS ${COIL_FUZZ_TARGETS})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz-targets.txt "")
foreach(t ${COIL_FUZZ_TARGETS})
  file(APPEND ${CMAKE_CURRENT_BINARY_DIR}/fuzz-targets.txt "${t}\n")
endforeach()
