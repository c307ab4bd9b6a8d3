cmake_minimum_required(VERSION 3.25)
project(rigidbatch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RIGIDBATCH_BUILD_TESTS "Build the test suite" ON)
option(RIGIDBATCH_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(RIGIDBATCH_BUILD_TOOLS "Build the command-line tool rigidbatch (needs CLI11)" ON)
option(RIGIDBATCH_WERROR "Treat warnings in project code as errors" OFF)
option(RIGIDBATCH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# The Python package (python/), on by default when pybind11 is found; built for Debian's
# /usr/bin/python3 unless -DPython_EXECUTABLE names another (the python3 first on PATH may not be it).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the rigidbatch package is built and tested for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
# Off by default in sanitizer builds: Python cannot load a module built with AddressSanitizer
# unless the sanitizer runtime is preloaded into the interpreter.
set(python_default OFF)
if(pybind11_FOUND AND NOT RIGIDBATCH_SANITIZE)
  set(python_default ON)
endif()
option(RIGIDBATCH_BUILD_PYTHON "Build the Python package rigidbatch (needs pybind11-dev, python3-dev)" ${python_default})
option(BUILD_SHARED_LIBS "rigidbatch::rigidbatch is the shared library (both are always built and installed)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(RigidbatchDependencies)
include(RigidbatchWarnings)

if(RIGIDBATCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(kernels)
add_subdirectory(src/trajectory)
if(RIGIDBATCH_BUILD_TOOLS)
  add_subdirectory(tools/rigidbatch)
endif()

if(RIGIDBATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RIGIDBATCH_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "RIGIDBATCH_BUILD_PYTHON needs pybind11: install the Debian packages 'pybind11-dev' and "
                        "'python3-dev', or configure with -DRIGIDBATCH_BUILD_PYTHON=OFF")
  endif()
  add_subdirectory(python)
endif()
if(RIGIDBATCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(RigidbatchInstall)
