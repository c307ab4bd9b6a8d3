#pragma once
// The table of kernel entry points for one ISA. Baseline-safe: function pointer types only.
#include <cstddef>

namespace rigidbatch::detail {

// in: one pointer per input plane; uniform: scalars shared by every element (may be null when the
// operation has none); out: one pointer per output plane; n elements.
template <class T>
using kernel_fn = void (*)(const T* const* in, const T* uniform, T* const* out, std::size_t n);

template <class T>
struct kernel_table {
#define RB_OP(name, op) kernel_fn<T> name = nullptr;
#include "so3/ops.def"
#include "quat/ops.def"
#include "se3/ops.def"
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
