#pragma once
// The kernel table of the active ISA (baseline code).
#include "dispatch/table.hpp"

namespace rigidbatch::detail {

struct isa_tables {
  const char* name;
  kernel_table<float> f32;
  kernel_table<double> f64;
};

// Chooses the ISA at first use (RIGIDBATCH_ARCH, else the best available); throws
// rigidbatch::error if RIGIDBATCH_ARCH names one that cannot be used.
const isa_tables& active_tables();

template <class T> const kernel_table<T>& active_table();
template <> inline const kernel_table<float>& active_table<float>() { return active_tables().f32; }
template <> inline const kernel_table<double>& active_table<double>() { return active_tables().f64; }

}  // namespace rigidbatch::detail
