#pragma once
// The one loop every operation runs in (compiled per ISA).
//
// An operation Op is a struct with
//   static constexpr std::size_t inputs, outputs, uniforms;
//   template <class B> static void apply(const B* in, const B* uniform, B* out);
// where in/out hold one register per plane and uniform one broadcast register per shared scalar.
// run_batch loads a register from every input plane, calls Op::apply, stores every output plane.
// All loads of a block happen before its stores, so an output plane may be an input plane.
// The tail (n % W elements) goes through a zero-filled register-sized buffer on the stack and the
// same Op::apply: no access outside the batch, and every element gets the same numerics.
#include <cstddef>
#include <cstring>

#include "simd/math.hpp"

namespace rigidbatch::detail {

template <std::size_t N>
constexpr std::size_t at_least_one = N == 0 ? 1 : N;

template <class Op, class T, class Arch>
void run_batch(const T* const* in, const T* uniform, T* const* out, std::size_t n) {
  using B = xsimd::batch<T, Arch>;
  constexpr std::size_t W = B::size;
  constexpr std::size_t NI = Op::inputs, NO = Op::outputs, NU = Op::uniforms;

  B u[at_least_one<NU>];
  for (std::size_t k = 0; k < NU; ++k) u[k] = B(uniform[k]);

  // Local copies of the plane pointers: the compiler cannot prove the stores leave in[] and out[]
  // unchanged, and would reload every pointer on every block.
  const T* src[at_least_one<NI>];
  T* dst[at_least_one<NO>];
  RB_UNROLL for (std::size_t k = 0; k < NI; ++k) src[k] = in[k];
  RB_UNROLL for (std::size_t k = 0; k < NO; ++k) dst[k] = out[k];

  // Fully unrolled and scoped to one block, the register arrays x and y live in registers.
  std::size_t i = 0;
  for (; i + W <= n; i += W) {
    B x[at_least_one<NI>];
    B y[at_least_one<NO>];
    RB_UNROLL for (std::size_t k = 0; k < NI; ++k) x[k] = B::load_unaligned(src[k] + i);
    Op::apply(x, u, y);
    RB_UNROLL for (std::size_t k = 0; k < NO; ++k) y[k].store_unaligned(dst[k] + i);
  }
  if (i == n) return;

  B x[at_least_one<NI>];
  B y[at_least_one<NO>];

  const std::size_t rest = n - i;
  alignas(64) T buf[W];
  for (std::size_t k = 0; k < NI; ++k) {
    std::memset(buf, 0, sizeof buf);
    std::memcpy(buf, in[k] + i, rest * sizeof(T));
    x[k] = B::load_aligned(buf);
  }
  Op::apply(x, u, y);
  for (std::size_t k = 0; k < NO; ++k) {
    y[k].store_aligned(buf);
    std::memcpy(out[k] + i, buf, rest * sizeof(T));
  }
}

}  // namespace rigidbatch::detail
