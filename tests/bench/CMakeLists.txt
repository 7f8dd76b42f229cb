# Google Benchmark programs: built, never run as tests.  Every bench_*.cpp
# here becomes its own executable linked with the static library, with src/
# and tests/unit (for the oracles) on the include path; adding a benchmark
# is adding a file.
# Google Benchmark is looked for only here, i.e. only with COIL_BUILD_TESTS
# and COIL_BUILD_BENCH.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "libcoil's benchmarks need Google Benchmark (Debian: libbenchmark-dev; "
    "scripts/setup-debian.sh installs it).  Or configure with -DCOIL_BUILD_BENCH=OFF.")
endif()

file(GLOB COIL_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${COIL_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE
    ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/unit)
  target_link_libraries(${name} PRIVATE coil_static benchmark::benchmark Eigen3::Eigen
                        fmt::fmt-header-only)
  target_compile_options(${name} PRIVATE ${COIL_WARNINGS})
  # Some set the research knobs of coil/coil_experimental.h.
  target_compile_definitions(${name} PRIVATE COIL_EXPERIMENTAL_API)
endforeach()
