# The test suite: every kernel on every ISA this CPU has, against the reference; dispatch, driver,
# layout and argument checks; and object-file checks against the ODR hazard of DESIGN.md.
include(GoogleTest)

# One executable of every tests/<name>_test.cpp: linked once, and one registry of tests, which the
# manifest test (every operation has a reference comparison on every ISA) reads.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(rigidbatch_tests ${test_sources} support/coverage.cpp)
target_include_directories(rigidbatch_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(RIGIDBATCH_SANITIZE)
  # The null and alignment checks on every pointer access of the inlined Eigen and GoogleTest code
  # double the tests' compile time under the sanitizers (se3_test: 48 s of CPU against 25 s); the
  # library's baseline code keeps them, and AddressSanitizer still checks every access.
  target_compile_options(rigidbatch_tests PRIVATE -fno-sanitize=alignment,null)
endif()
target_link_libraries(rigidbatch_tests PRIVATE rigidbatch_eigen rigidbatch_trajectory GTest::gtest_main rigidbatch_warnings)
# The real trajectories of the metrics tests (skipped, and said so, when the folder is absent).
set(RIGIDBATCH_TRAJECTORY_DATA "${PROJECT_SOURCE_DIR}/../shared/data/trajectories" CACHE PATH
    "Folder of the TUM trajectories the metrics tests compare with evo's values")
target_compile_definitions(rigidbatch_tests PRIVATE RIGIDBATCH_TRAJECTORY_DATA="${RIGIDBATCH_TRAJECTORY_DATA}")
gtest_discover_tests(rigidbatch_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Object-file checks against the ODR hazard (DESIGN.md, "Dispatch").
find_program(RIGIDBATCH_OBJDUMP objdump REQUIRED)
find_program(RIGIDBATCH_NM nm REQUIRED)
string(REPLACE ";" " " isa_words "${RIGIDBATCH_ISAS}")
set(isa_object_files "")
foreach(t IN LISTS RIGIDBATCH_ISA_TARGETS)
  list(APPEND isa_object_files $<TARGET_OBJECTS:${t}>)
endforeach()
add_test(NAME objects.baseline_has_no_vex
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/objects/baseline_has_no_vex.sh ${RIGIDBATCH_OBJDUMP}
          "${isa_words}" $<TARGET_OBJECTS:rigidbatch_base> ${isa_object_files}
  COMMAND_EXPAND_LISTS)
add_test(NAME objects.isa_weak_symbols_are_private
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/objects/isa_weak_symbols_are_private.sh ${RIGIDBATCH_NM}
          "${isa_words}" $<TARGET_OBJECTS:rigidbatch_base> ${isa_object_files}
  COMMAND_EXPAND_LISTS)
add_test(NAME objects.exports_are_the_api
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/objects/exports_are_the_api.sh ${RIGIDBATCH_NM}
          $<TARGET_FILE:rigidbatch_static> $<TARGET_FILE:rigidbatch_shared>)

# The benchmark regression tool.
add_test(NAME tools.compare_flags_regressions
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_flags_regressions.sh
          ${PROJECT_SOURCE_DIR}/bench/compare.py)

# The command-line tool, run as a user runs it (tests/cli/cli_test.sh).
if(TARGET rigidbatch_cli)
  foreach(case usage convert transform velocity bad_input cloud real_data)
    add_test(NAME cli.${case}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:rigidbatch_cli>
              ${RIGIDBATCH_TRAJECTORY_DATA} ${case})
  endforeach()
  set_tests_properties(cli.real_data PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: no trajectory data")
endif()
