#pragma once
// The one loop every operation runs in (compiled per ISA).
//
// An operation Op derives from op_shape<inputs, outputs, uniforms> and provides
//   template <class B> RB_KERNEL static void apply(const B* in, const B* uniform, B* out);
// where in/out hold one register per plane and uniform one broadcast register per shared scalar.
//
// SoA planes: run_contiguous loads a register from every input plane, calls Op::apply, stores
// every output plane. All loads of a block happen before its stores, so an output plane may be an
// input plane. The tail (n % W elements) goes through a zero-filled register-sized buffer on the
// stack and the same Op::apply: no access outside the batch, and every element gets the same
// numerics.
//
// Strided (array-of-structs) planes: run_batch stages them through L1-sized SoA tiles on the
// stack (gather, run_contiguous on the tile, scatter), so register kernels only ever see SoA.
// Tiles are whole registers, so staging changes no element's numerics either. A tile is gathered
// completely before any of it is written back: an AoS output may be its own input (in place).
#include <algorithm>
#include <cstddef>
#include <cstring>

#include "dispatch/table.hpp"
#include "simd/math.hpp"
#include "simd/stream_store.hpp"

namespace rigidbatch::detail {

template <std::size_t N>
constexpr std::size_t at_least_one = N == 0 ? 1 : N;

// Whole registers: elements [0, n - n % W).
template <bool Stream, class Op, class T, class Arch>
std::size_t run_blocks(const T* const* in, const xsimd::batch<T, Arch>* u, T* const* out, std::size_t n) {
  using B = xsimd::batch<T, Arch>;
  constexpr std::size_t W = B::size;
  constexpr std::size_t NI = Op::inputs, NO = Op::outputs;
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
    if constexpr (Stream) {
      RB_UNROLL for (std::size_t k = 0; k < NO; ++k) store_stream(y[k], dst[k] + i);
    } else {
      RB_UNROLL for (std::size_t k = 0; k < NO; ++k) y[k].store_unaligned(dst[k] + i);
    }
  }
  return i;
}

// stream: output planes are register-aligned and large; see simd/stream_store.hpp.
template <class Op, class T, class Arch>
void run_contiguous(const T* const* in, const T* uniform, T* const* out, std::size_t n,
                    bool stream = false) {
  using B = xsimd::batch<T, Arch>;
  constexpr std::size_t W = B::size;
  constexpr std::size_t NI = Op::inputs, NO = Op::outputs, NU = Op::uniforms;

  B u[at_least_one<NU>];
  for (std::size_t k = 0; k < NU; ++k) u[k] = B(uniform[k]);

  std::size_t i;
  if (stream) {
    i = run_blocks<true, Op, T, Arch>(in, u, out, n);
    stream_fence<Arch>();
  } else {
    i = run_blocks<false, Op, T, Arch>(in, u, out, n);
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

// Elements per staging tile: about 16 KiB of tile for all planes together (a third of L1),
// rounded down to whole registers.
template <class Op, class T, std::size_t W>
constexpr std::size_t staging_tile() {
  constexpr std::size_t planes = Op::inputs + Op::outputs;
  constexpr std::size_t fit = 16384 / (planes * sizeof(T));
  return std::max(W, fit / W * W);
}

template <class Op, class T, class Arch>
void run_staged(const batch_args<T>& a, std::size_t n) {
  constexpr std::size_t W = xsimd::batch<T, Arch>::size;
  constexpr std::size_t NI = Op::inputs, NO = Op::outputs;
  constexpr std::size_t tile = staging_tile<Op, T, W>();
  alignas(64) T in_tile[at_least_one<NI>][tile];
  alignas(64) T out_tile[at_least_one<NO>][tile];
  const T* src[at_least_one<NI>];
  T* dst[at_least_one<NO>];
  auto in_stride = [&](std::size_t k) { return a.in_stride ? a.in_stride[k] : 1; };
  auto out_stride = [&](std::size_t k) { return a.out_stride ? a.out_stride[k] : 1; };

  for (std::size_t first = 0; first < n; first += tile) {
    const std::size_t m = std::min(tile, n - first);
    // Contiguous planes are used where they are; strided ones are gathered into the tile.
    for (std::size_t k = 0; k < NI; ++k) {
      const std::size_t s = in_stride(k);
      const T* p = a.in[k] + first * s;
      if (s == 1) {
        src[k] = p;
        continue;
      }
      for (std::size_t j = 0; j < m; ++j) in_tile[k][j] = p[j * s];
      src[k] = in_tile[k];
    }
    for (std::size_t k = 0; k < NO; ++k)
      dst[k] = out_stride(k) == 1 ? a.out[k] + first : out_tile[k];
    run_contiguous<Op, T, Arch>(src, a.uniform, dst, m);
    for (std::size_t k = 0; k < NO; ++k) {
      const std::size_t s = out_stride(k);
      if (s == 1) continue;
      T* p = a.out[k] + first * s;
      for (std::size_t j = 0; j < m; ++j) p[j * s] = out_tile[k][j];
    }
  }
}

template <class Op, class T, class Arch>
void run_batch(const batch_args<T>& a, std::size_t n) {
  if (!a.in_stride && !a.out_stride)
    run_contiguous<Op, T, Arch>(a.in, a.uniform, a.out, n, a.stream);
  else
    run_staged<Op, T, Arch>(a, n);
}

}  // namespace rigidbatch::detail
