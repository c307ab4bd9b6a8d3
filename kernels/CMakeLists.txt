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
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/families.def families_def)
string(REGEX MATCHALL "X\\([a-z0-9_]+, isa\\)" family_entries "${families_def}")
set(RIGIDBATCH_FAMILIES "")
foreach(entry IN LISTS family_entries)
  string(REGEX REPLACE "X\\(([a-z0-9_]+), isa\\)" "\\1" family "${entry}")
  list(APPEND RIGIDBATCH_FAMILIES ${family})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS families.def)

set(isa_sources "")
foreach(FAMILY IN LISTS RIGIDBATCH_FAMILIES)
  foreach(ISA IN LISTS RIGIDBATCH_ISAS)
    set(tu ${CMAKE_CURRENT_BINARY_DIR}/isa/${FAMILY}_${ISA}.cpp)
    configure_file(isa/family_isa.cpp.in ${tu} @ONLY)
    # ISA objects are always optimised: at -O0 xsimd leaves dozens of plain inline helpers as weak
    # symbols shared between ISA objects (the ODR hazard in DESIGN.md). Never LTO.
    # -fvect-cost-model=dynamic lets -O2 vectorise the driver's strided gathers with permutes.
    set(isa_options ${RIGIDBATCH_FLAGS_${ISA}} -O2 -fvect-cost-model=dynamic -fno-lto)
    if(RIGIDBATCH_SANITIZE)
      # Sanitizer instrumentation makes GCC 12 see xsimd's rem_pio2 arrays as maybe-uninitialized.
      # AddressSanitizer's stack instrumentation of the fully inlined kernels takes GCC ~5 minutes
      # per ISA object; without it (8 s) every access to the batches themselves, which live on the
      # heap, is still checked.
      list(APPEND isa_options -Wno-maybe-uninitialized --param=asan-stack=0
           -fno-sanitize-address-use-after-scope)
    endif()
    set_source_files_properties(${tu} PROPERTIES COMPILE_OPTIONS "${isa_options}")
    list(APPEND isa_sources ${tu})
  endforeach()
endforeach()
set(RIGIDBATCH_ISA_SOURCES ${isa_sources} PARENT_SCOPE)

# Baseline sources: the public entry points of every family (api/<family>.cpp and friends),
# argument checks, dispatch and threading.
file(GLOB api_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
add_library(rigidbatch
  ${api_sources}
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
