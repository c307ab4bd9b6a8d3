# The library: baseline code (API, checks, dispatch, threads) plus every family compiled per ISA.

# ISA name -> compile flags. The baseline (sse2) uses the compiler's x86-64 defaults.
set(RIGIDBATCH_ISAS sse2 sse4_2 avx2 avx512)
set(RIGIDBATCH_FLAGS_sse2 "")
set(RIGIDBATCH_FLAGS_sse4_2 -msse4.2 -mpopcnt)
set(RIGIDBATCH_FLAGS_avx2 -mavx2 -mfma)
# GCC 12's own AVX-512 intrinsic headers trip -W(maybe-)uninitialized at -O2.
set(RIGIDBATCH_FLAGS_avx512 -mavx512f -mavx512cd -mavx512dq -mavx512bw -mavx512vl -mfma
    -Wno-maybe-uninitialized -Wno-uninitialized)

# Families come from families.def, the list the dispatch table also reads.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/families.def family_lines REGEX "X\\(([a-z0-9_]+), isa\\)")
set(RIGIDBATCH_FAMILIES "")
foreach(line IN LISTS family_lines)
  string(REGEX REPLACE ".*X\\(([a-z0-9_]+), isa\\).*" "\\1" family "${line}")
  list(APPEND RIGIDBATCH_FAMILIES ${family})
endforeach()

set(isa_sources "")
foreach(FAMILY IN LISTS RIGIDBATCH_FAMILIES)
  foreach(ISA IN LISTS RIGIDBATCH_ISAS)
    set(tu ${CMAKE_CURRENT_BINARY_DIR}/isa/${FAMILY}_${ISA}.cpp)
    configure_file(isa/family_isa.cpp.in ${tu} @ONLY)
    # ISA objects are always optimised: at -O0 xsimd leaves dozens of plain inline helpers as weak
    # symbols shared between ISA objects (the ODR hazard in DESIGN.md). Never LTO.
    set_source_files_properties(${tu} PROPERTIES
      COMPILE_OPTIONS "${RIGIDBATCH_FLAGS_${ISA}};-O2;-fno-lto")
    list(APPEND isa_sources ${tu})
  endforeach()
endforeach()
set(RIGIDBATCH_ISA_SOURCES ${isa_sources} PARENT_SCOPE)

add_library(rigidbatch
  api/checked_call.cpp
  api/so3.cpp
  dispatch/cpu_features.cpp
  dispatch/dispatch.cpp
  driver/parallel.cpp
  ${isa_sources})
add_library(rigidbatch::rigidbatch ALIAS rigidbatch)
set_target_properties(rigidbatch PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
target_include_directories(rigidbatch
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rigidbatch PRIVATE $<BUILD_INTERFACE:xsimd> $<BUILD_INTERFACE:rigidbatch_warnings>
  PUBLIC OpenMP::OpenMP_CXX)
