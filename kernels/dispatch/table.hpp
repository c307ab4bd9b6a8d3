#pragma once
// The table of kernel entries for one ISA: one field per row of every family's ops.def, each the
// driver's function for that operation with the operation's shape. Baseline-safe: function
// pointer types only.
#include <cstddef>
#include <cstdint>

#include "op_rows.hpp"

namespace rigidbatch::detail {

// The planes of one call. Element i of input plane k is in[k][i * in_stride[k]] (likewise for
// outputs); a null stride array means every plane of that side is contiguous (stride 1), the SoA
// fast path. Strides other than 1 are array-of-structs layouts: interleaved xyz (stride 3),
// 16-byte points (4), arrays of Eigen matrices (9, 16, ...). uniform: scalars shared by every
// element (null when the operation has none).
// stream: write outputs with non-temporal stores (only set for large calls; contiguous output
// planes are then 64-byte aligned, array-of-structs outputs are aligned where the driver finds).
// whole_structs: the planes are x y z of structs of in_stride[0] scalars on both sides, and the
// output structs' other scalars are copied from the input's (point clouds, as PCL does it), so
// that whole structs are stored and can stream; never set for plain strided views, whose
// neighbouring scalars are not the operation's to write.
template <class T>
struct batch_args {
  const T* const* in;
  const std::size_t* in_stride;
  const T* uniform;
  T* const* out;
  const std::size_t* out_stride;
  bool stream = false;
  bool whole_structs = false;
};

template <class T>
using kernel_fn = void (*)(const batch_args<T>& args, std::size_t n);

// Planes an operation may have on one side; checked against every row where it is compiled.
// The widest rows: the joint frames of 16 joints (192 output planes) and the grasp of 8 contacts
// (8 x (12 + 6) = 144 inputs). Only per-call arrays of plane pointers and strides are sized by it
// (kernels/api/checked_call.cpp: 8 KiB of stack, kernels/driver/parallel.cpp: 4 KiB per chunk);
// the driver's own arrays are sized by each operation's shape.
constexpr std::size_t max_planes = 256;

// One operation on one ISA: the driver's loop for it and the planes it reads, writes and shares.
template <class T>
struct op_entry {
  kernel_fn<T> run = nullptr;
  std::size_t inputs = 0, outputs = 0, uniforms = 0;
};

template <class T>
struct kernel_table {
#define RB_OP(entry, function, op, ...) op_entry<T> entry;
#define RB_ENTRY(entry, op, ...) op_entry<T> entry;
#include "all_ops.inc"
#undef RB_ENTRY
#undef RB_OP
};

// A hash of every row as the translation unit compiling it read them (names, operation types,
// arguments and their plane counts). Each ISA object and the dispatcher must agree on it before a
// table is filled: an object compiled from other rows, left stale by a build interrupted while
// an ops.def changed, would write its entries at another table's offsets.
constexpr std::uint64_t signature_mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 1099511628211ull; }
constexpr std::uint64_t signature_of(const char* s, std::uint64_t h) {
  for (; *s; ++s) h = signature_mix(h, static_cast<unsigned char>(*s));
  return h;
}
constexpr std::uint64_t table_signature() {
  std::uint64_t h = 14695981039346656037ull;
#define RB_ENTRY(entry, op, ...)                                                      \
  h = signature_of(#entry ";" #op ";" #__VA_ARGS__ "\n", h);                           \
  h = signature_mix(signature_mix(signature_mix(h, RB_ROW_INPUTS(__VA_ARGS__)),        \
                                  RB_ROW_OUTPUTS(__VA_ARGS__)),                        \
                    RB_ROW_UNIFORM_COUNT(__VA_ARGS__));
#define RB_OP(entry, function, op, ...) RB_ENTRY(entry, op, __VA_ARGS__)
#include "all_ops.inc"
#undef RB_OP
#undef RB_ENTRY
  return h;
}

// One fill function per family and ISA, each defined in that family's TU for that ISA: it fills
// the family's entries and returns true if `signature` is its own table_signature(), and
// otherwise touches nothing and returns false.
#define RB_DECLARE_FILL(family, isa) \
  bool fill_##family##_##isa(kernel_table<float>&, kernel_table<double>&, std::uint64_t signature);
#define RB_ISA_ROW(isa, arch, bytes, flags) RB_FAMILIES(RB_DECLARE_FILL, isa)
#include "families.def"
#include "built_isas.def"
#undef RB_ISA_ROW
#undef RB_DECLARE_FILL

}  // namespace rigidbatch::detail
