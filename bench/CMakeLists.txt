# rigidbatch_bench: Google Benchmark rows for every operation (see bench/main.cpp); each family's
# rows live in bench/<family>_bench.cpp.
file(GLOB family_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)

# Peers compiled per ISA (bench/native/peers.hpp): plain and Eigen loops built with each ISA's
# flags, as a user's own code is, each ISA's object linked into one whose symbols are all local
# but its two table functions, so that no inline function of Eigen compiled for one ISA can stand
# in for another's.
find_program(RIGIDBATCH_BENCH_OBJCOPY NAMES objcopy REQUIRED)
set(native_objects "")
foreach(ISA IN LISTS RIGIDBATCH_ISAS)
  add_library(rigidbatch_bench_native_${ISA} OBJECT native/peers_isa.cpp)
  target_compile_definitions(rigidbatch_bench_native_${ISA} PRIVATE RB_NATIVE_ISA=${ISA} EIGEN_DONT_PARALLELIZE)
  target_compile_options(rigidbatch_bench_native_${ISA} PRIVATE ${RIGIDBATCH_FLAGS_${ISA}} -O3 -fno-lto
                         -fvisibility=hidden -fvisibility-inlines-hidden)
  target_include_directories(rigidbatch_bench_native_${ISA} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rigidbatch_bench_native_${ISA} PRIVATE Eigen3::Eigen rigidbatch_warnings)
  set_target_properties(rigidbatch_bench_native_${ISA} PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
  set(linked ${CMAKE_CURRENT_BINARY_DIR}/native_${ISA}.o)
  add_custom_command(OUTPUT ${linked}
    COMMAND ${CMAKE_LINKER} -r --force-group-allocation -o ${linked} $<TARGET_OBJECTS:rigidbatch_bench_native_${ISA}>
    COMMAND ${RIGIDBATCH_BENCH_OBJCOPY} --wildcard "--keep-global-symbol=_ZN10rigidbatch5bench6native*isa_peers_*"
            ${linked}
    DEPENDS rigidbatch_bench_native_${ISA} $<TARGET_OBJECTS:rigidbatch_bench_native_${ISA}>
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "Linking the ${ISA} benchmark peers into one object with local symbols")
  list(APPEND native_objects ${linked})
endforeach()
set_source_files_properties(${native_objects} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)

add_executable(rigidbatch_bench
  main.cpp
  ${family_benches}
  native/lookup.cpp
  ${native_objects}
  support/harness.cpp
  support/summary_reporter.cpp
  support/traffic.cpp)
# tests/ for the input builders the benchmarks share with the tests (tests/support/batches.hpp).
target_include_directories(rigidbatch_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
# The list of instruction sets, and nothing else of the library's internals.
set_source_files_properties(native/lookup.cpp PROPERTIES INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/kernels;${RIGIDBATCH_GENERATED_DIR}")
target_link_libraries(rigidbatch_bench PRIVATE rigidbatch Eigen3::Eigen benchmark::benchmark OpenMP::OpenMP_CXX
  rigidbatch_warnings)

if(RIGIDBATCH_BUILD_TESTS)
  # Every operation of the library has benchmark rows (bench/main.cpp, --check_coverage).
  add_test(NAME bench.covers_every_operation COMMAND rigidbatch_bench --check_coverage)
endif()

# rigidbatch_trajectory_bench: trajectory file I/O and metrics, end to end (bench/trajectory/).
add_executable(rigidbatch_trajectory_bench trajectory/trajectory_io.cpp)
target_link_libraries(rigidbatch_trajectory_bench PRIVATE rigidbatch::trajectory benchmark::benchmark
  OpenMP::OpenMP_CXX rigidbatch_warnings)
if(RIGIDBATCH_BUILD_TESTS)
  # Runs every row once on a small stream: the rows check their results.
  add_test(NAME bench.trajectory_smoke COMMAND rigidbatch_trajectory_bench --poses=2000 --benchmark_min_time=0.0001)
endif()
