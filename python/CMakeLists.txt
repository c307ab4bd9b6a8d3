# The Python package rigidbatch: the compiled core _rigidbatch (pybind11) beside the pure-Python
# modules, assembled in <build>/python/rigidbatch so that PYTHONPATH=<build>/python imports it
# from the build tree, and installed into RIGIDBATCH_PYTHON_INSTALL_DIR.
set(RIGIDBATCH_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the rigidbatch package (relative to the prefix, or absolute)")
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/rigidbatch)

# NO_EXTRAS: no LTO (DESIGN.md keeps the library out of LTO; the module gains nothing from it).
pybind11_add_module(_rigidbatch MODULE NO_EXTRAS src/module.cpp src/run_operation.cpp src/chain_binding.cpp
                    src/trajectory_binding.cpp)
# The static library (compiled -fPIC: CMAKE_POSITION_INDEPENDENT_CODE) goes inside the module, so
# the package needs no librigidbatch.so at run time; --exclude-libs keeps its symbols out of the
# module's dynamic symbol table, and the version script hides everything but the init function.
target_link_libraries(_rigidbatch PRIVATE rigidbatch_trajectory rigidbatch_static rigidbatch_warnings)
target_link_options(_rigidbatch PRIVATE -Wl,--exclude-libs,ALL -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/exports.map)
set_property(TARGET _rigidbatch APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/exports.map)
set_target_properties(_rigidbatch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

file(GLOB py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rigidbatch/*.py)
set(py_copies "")
foreach(src IN LISTS py_sources)
  get_filename_component(file ${src} NAME)
  add_custom_command(OUTPUT ${package_dir}/${file} COMMAND ${CMAKE_COMMAND} -E copy ${src} ${package_dir}/${file}
                     DEPENDS ${src} VERBATIM)
  list(APPEND py_copies ${package_dir}/${file})
endforeach()
add_custom_target(rigidbatch_python_files ALL DEPENDS ${py_copies})
add_dependencies(_rigidbatch rigidbatch_python_files)

install(TARGETS _rigidbatch LIBRARY DESTINATION ${RIGIDBATCH_PYTHON_INSTALL_DIR}/rigidbatch)
install(FILES ${py_sources} DESTINATION ${RIGIDBATCH_PYTHON_INSTALL_DIR}/rigidbatch)

# pytest, one ctest entry per test file (they run in parallel under ctest -j); the real trajectories
# of test_trajectory.py are the C++ metrics tests' folder (tests/CMakeLists.txt).
if(RIGIDBATCH_BUILD_TESTS)
  file(GLOB py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t IN LISTS py_tests)
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};RIGIDBATCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};RIGIDBATCH_TRAJECTORY_DATA=${RIGIDBATCH_TRAJECTORY_DATA}"
      TIMEOUT 600)
    # The command-line tool, whose ape/rpe --json the trajectory metrics are compared with.
    if(TARGET rigidbatch_cli)
      set_property(TEST python.${name} APPEND PROPERTY ENVIRONMENT "RIGIDBATCH_CLI=$<TARGET_FILE:rigidbatch_cli>")
    endif()
  endforeach()
endif()
