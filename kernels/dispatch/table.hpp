#pragma once
// The table of kernel entry points for one ISA. Baseline-safe: function pointer types only.
#include <cstddef>

namespace rigidbatch::detail {

// The planes of one call. Element i of input plane k is in[k][i * in_stride[k]] (likewise for
// outputs); a null stride array means every plane of that side is contiguous (stride 1), the SoA
// fast path. Strides other than 1 are array-of-structs layouts: interleaved xyz (stride 3),
// 16-byte points (4), arrays of Eigen matrices (9, 16, ...). uniform: scalars shared by every
// element (null when the operation has none).
// stream: write outputs with non-temporal stores (only set for large calls; contiguous output
// planes are then 64-byte aligned, array-of-structs outputs are aligned where the driver finds).
template <class T>
struct batch_args {
  const T* const* in;
  const std::size_t* in_stride;
  const T* uniform;
  T* const* out;
  const std::size_t* out_stride;
  bool stream = false;
};

template <class T>
using kernel_fn = void (*)(const batch_args<T>& args, std::size_t n);

template <class T>
struct kernel_table {
#define RB_OP(name, op) kernel_fn<T> name = nullptr;
#include "so3/ops.def"
#include "quat/ops.def"
#include "se3/ops.def"
#include "layout/ops.def"
#undef RB_OP
};

// One fill function per family and ISA, each defined in that family's TU for that ISA.
#define RB_DECLARE_FILL(family, isa) \
  void fill_##family##_##isa(kernel_table<float>&, kernel_table<double>&);
#define RB_DECLARE_FILLS(isa) RB_FAMILIES(RB_DECLARE_FILL, isa)
#include "families.def"
RB_DECLARE_FILLS(sse2)
RB_DECLARE_FILLS(sse4_2)
RB_DECLARE_FILLS(avx2)
RB_DECLARE_FILLS(avx512)
#undef RB_DECLARE_FILLS
#undef RB_DECLARE_FILL

}  // namespace rigidbatch::detail
