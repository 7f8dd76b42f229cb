# coil-arena: the paper's experiments (Tables II and III) in a simulated
# arena, with libcoil as the learner through its public C API only.
# docs/ARENA.md says what it does.

# The simulation, the expert, the scorer and the peer: no libcoil calls.
add_library(coil_arena_sim STATIC
  world.cpp task1.cpp task2.cpp expert.cpp scoring.cpp scoring_across.cpp peer.cpp tree_peer.cpp candidate_peer.cpp svg.cpp
  progress.cpp distractors.cpp combinations.cpp calibration.cpp)
target_include_directories(coil_arena_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The report's types name coil_stats; the header is all it needs.
target_include_directories(coil_arena_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(coil_arena_sim PRIVATE ${COIL_WARNINGS})

# The bots' use of libcoil: sensors (feature helpers), learner, trials.
add_library(coil_arena_bots STATIC
  features.cpp imitator.cpp channel_layout.cpp settings.cpp whatif.cpp experiment.cpp report.cpp
  json.cpp options.cpp)
target_link_libraries(coil_arena_bots PUBLIC coil_arena_sim coil)
target_compile_options(coil_arena_bots PRIVATE ${COIL_WARNINGS})

add_executable(coil-arena main.cpp)
target_link_libraries(coil-arena PRIVATE coil_arena_bots)
target_compile_options(coil-arena PRIVATE ${COIL_WARNINGS})

# Tests (registered when the project's tests are on).
# An arena test: tests/test_<name>.cpp linked with `lib` (the simulation
# alone where the test needs no libcoil), with the project's warnings.
function(arena_test name lib)
  add_executable(arena_test_${name} tests/test_${name}.cpp)
  target_link_libraries(arena_test_${name} PRIVATE ${lib})
  target_compile_options(arena_test_${name} PRIVATE ${COIL_WARNINGS})
endfunction()
arena_test(scoring coil_arena_sim)
arena_test(world coil_arena_bots)
arena_test(tree_peer coil_arena_sim)
arena_test(distractors coil_arena_bots)
arena_test(task3 coil_arena_bots)
arena_test(record coil_arena_bots)
arena_test(library_tree coil_arena_bots)
arena_test(calibration coil_arena_sim)

if(COIL_BUILD_TESTS)
  add_test(NAME arena_scoring COMMAND arena_test_scoring)
  add_test(NAME arena_distractors COMMAND arena_test_distractors)
  add_test(NAME arena_tree_peer COMMAND arena_test_tree_peer)
  add_test(NAME arena_world COMMAND arena_test_world)
  add_test(NAME arena_task3 COMMAND arena_test_task3)
  add_test(NAME arena_calibration COMMAND arena_test_calibration)
  # --record's recording replays to what the trial learned.
  add_test(NAME arena_record COMMAND arena_test_record)
  add_test(NAME arena_library_tree COMMAND arena_test_library_tree)
  # The same seed gives byte-identical output.
  add_test(NAME arena_deterministic
    COMMAND ${CMAKE_COMMAND} -DARENA=$<TARGET_FILE:coil-arena>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/deterministic.cmake)
  # So do the distractors (seeded from the trial seed) and the richer
  # perception.
  add_test(NAME arena_deterministic_distractors
    COMMAND ${CMAKE_COMMAND} -DARENA=$<TARGET_FILE:coil-arena>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism_distractors
            "-DEXTRA=--distractors;3;--perception;distance,line_of_fire"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/deterministic.cmake)
  # Task 3 too, with and without distractors.
  add_test(NAME arena_deterministic_task3
    COMMAND ${CMAKE_COMMAND} -DARENA=$<TARGET_FILE:coil-arena>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism_task3
            "-DEXTRA=--task;3"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/deterministic.cmake)
  add_test(NAME arena_deterministic_task3_distractors
    COMMAND ${CMAKE_COMMAND} -DARENA=$<TARGET_FILE:coil-arena>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism_task3_distractors
            "-DEXTRA=--task;3;--distractors;3"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/deterministic.cmake)
  # Hand-backs after a 10 s demonstration: the learner hands back, learns
  # items while handed back, and hands back less by the end.
  add_test(NAME arena_handback
    COMMAND coil-arena --task 1 --trials 1 --seed 7 --no-progress --world demo_seconds=10
            --set handback_below=0.5)
  set_tests_properties(arena_handback PROPERTIES
    PASS_REGULAR_EXPRESSION "first third [1-9][0-9.]*%, last third 0%\\); items made while acting [1-9]")
  # Tasks 2 and 3 after a 10 s demonstration (COIL right in 0-7 % of the
  # classes): the expert takes over, mostly early, and what the instance
  # learns from it online lifts COIL's % correct after acting.
  add_test(NAME arena_handback_task2
    COMMAND coil-arena --task 2 --trials 1 --seed 7 --no-progress --world task2_cap=10
            --set handback_below=0.5)
  set_tests_properties(arena_handback_task2 PROPERTIES
    PASS_REGULAR_EXPRESSION "Total   COIL        0     3     0     0      0%.*first third [4-9][0-9.]*%, last third [0-9.]*%\\); items made while acting [1-9][0-9.]*; COIL's mean correct after acting [2-9][0-9.]*%")
  add_test(NAME arena_handback_task3
    COMMAND coil-arena --task 3 --trials 1 --seed 7 --no-progress --world task3_seconds=10
            --set handback_below=0.5)
  set_tests_properties(arena_handback_task3 PROPERTIES
    PASS_REGULAR_EXPRESSION "Total   COIL      3.33%.*first third [4-9][0-9.]*%, last third 0%\\); items made while acting [1-9][0-9.]*; COIL's mean correct after acting [2-9][0-9.]*%")
  # A short run of all three tables.
  add_test(NAME arena_reproduction_all
    COMMAND coil-arena --task all --trials 1 --seed 7 --no-progress --trace)
  set_tests_properties(arena_reproduction_all PROPERTIES
    PASS_REGULAR_EXPRESSION "TABLE II.*TABLE III.*TABLE T3.*Mean correct behaviour: COIL")
  # A short reproduction of both tables (two trials per tactic).
  add_test(NAME arena_reproduction
    COMMAND coil-arena --trials 2 --seed 7 --no-progress --trace
            --json-out ${CMAKE_CURRENT_BINARY_DIR}/reproduction.json)
  set_tests_properties(arena_reproduction PROPERTIES
    PASS_REGULAR_EXPRESSION "TABLE II.*Mean correct behaviour.*TABLE III.*Good in the key states")
endif()
