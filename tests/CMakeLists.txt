# The test suite: every kernel on every ISA this CPU has, against the reference; dispatch, driver,
# layout and argument checks; and object-file checks against the ODR hazard of DESIGN.md.
include(GoogleTest)

add_library(rigidbatch_test_support INTERFACE)
target_include_directories(rigidbatch_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rigidbatch_test_support INTERFACE rigidbatch Eigen3::Eigen GTest::gtest_main
  rigidbatch_warnings)

# One executable per tests/<name>_test.cpp.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src IN LISTS test_sources)
  get_filename_component(t ${src} NAME_WE)
  add_executable(${t} ${src})
  target_link_libraries(${t} PRIVATE rigidbatch_test_support)
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# Object-file checks against the ODR hazard (DESIGN.md, "Dispatch").
find_program(RIGIDBATCH_OBJDUMP objdump REQUIRED)
find_program(RIGIDBATCH_NM nm REQUIRED)
add_test(NAME objects.baseline_has_no_vex
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/objects/baseline_has_no_vex.sh ${RIGIDBATCH_OBJDUMP}
          $<TARGET_OBJECTS:rigidbatch>
  COMMAND_EXPAND_LISTS)
add_test(NAME objects.isa_weak_symbols_are_private
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/objects/isa_weak_symbols_are_private.sh ${RIGIDBATCH_NM}
          $<TARGET_OBJECTS:rigidbatch>
  COMMAND_EXPAND_LISTS)

# The benchmark regression tool.
add_test(NAME tools.compare_flags_regressions
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_flags_regressions.sh
          ${PROJECT_SOURCE_DIR}/bench/compare.py)
