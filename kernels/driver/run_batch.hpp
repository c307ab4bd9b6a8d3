#pragma once
// The one loop every operation runs in (compiled per ISA).
//
// An operation Op derives from op_shape<inputs, outputs, uniforms> and provides
//   template <class B> RB_KERNEL static void apply(const B* in, const B* uniform, B* out);
// where in/out hold one register per plane and uniform one broadcast register per shared scalar.
//
// SoA planes: run_contiguous loads a register from every input plane, calls Op::apply, stores
// every output plane. All loads of a block happen before its stores, so an output plane may be an
// input plane. The tail (n % W elements) goes through register-sized buffers on the stack, padded
// with copies of the last element, and the same loop: no access outside the batch, and
// every element gets the same numerics.
//
// Strided (array-of-structs) planes: run_batch stages them through L1-sized SoA tiles on the
// stack (gather, run_contiguous on the tile, scatter), so register kernels only ever see SoA.
// Tiles are whole registers, so staging changes no element's numerics either. A tile is gathered
// completely before any of it is written back: an AoS output may be its own input (in place).
// Affine maps of xyz structs (one pose for a cloud) skip the tiles: driver/affine_structs.hpp.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "dispatch/table.hpp"
#include "rigidbatch/tuning.hpp"
#include "driver/affine_structs.hpp"
#include "driver/op_shape.hpp"
#include "driver/structs.hpp"
#include "simd/math.hpp"
#include "simd/stream_store.hpp"

namespace rigidbatch::detail {

template <std::size_t N>
constexpr std::size_t at_least_one = N == 0 ? 1 : N;

// Elements ahead of the current block that large calls prefetch, per plane.
template <class T>
constexpr std::size_t prefetch_distance = tuning::prefetch_bytes / sizeof(T);

// Whole registers: elements [0, n - n % W). Never inlined, so that the full-register loop and the
// tail (run_contiguous) share one copy of the kernel; the call costs once per contiguous run.
template <bool Stream, class Op, class T, class Arch>
[[gnu::noinline]] std::size_t run_blocks(const T* const* in, const xsimd::batch<T, Arch>* u, T* const* out, std::size_t n) {
  using B = xsimd::batch<T, Arch>;
  constexpr std::size_t W = B::size;
  constexpr std::size_t NI = Op::inputs, NO = Op::outputs;
  // Local copies of the plane pointers: the compiler cannot prove the stores leave in[] and out[]
  // unchanged, and would reload every pointer on every block.
  const T* src[at_least_one<NI>];
  T* dst[at_least_one<NO>];
  RB_UNROLL for (std::size_t k = 0; k < NI; ++k) src[k] = in[k];
  RB_UNROLL for (std::size_t k = 0; k < NO; ++k) dst[k] = out[k];
  // Local copies of the broadcast uniforms for the same reason: xsimd's stores may alias any
  // register-typed memory, so through the pointer every block reloaded all of them (twelve loads
  // per block for one pose applied to points, against three loads of data).
  B uniform[at_least_one<Op::uniforms>];
  RB_UNROLL for (std::size_t k = 0; k < Op::uniforms; ++k) uniform[k] = u[k];

  // Fully unrolled and scoped to one block, the register arrays x and y live in registers.
  std::size_t i = 0;
  for (; i + W <= n; i += W) {
    B x[at_least_one<NI>];
    B y[at_least_one<NO>];
    if constexpr (Stream) {
      // Large calls: fetch each input plane well ahead. A compute-heavy kernel (so3_log) fills
      // the out-of-order window with arithmetic before the hardware prefetchers have ramped up.
      RB_UNROLL for (std::size_t k = 0; k < NI; ++k) __builtin_prefetch(src[k] + i + prefetch_distance<T>);
    }
    RB_UNROLL for (std::size_t k = 0; k < NI; ++k) x[k] = B::load_unaligned(src[k] + i);
    Op::apply(x, uniform, y);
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

  // A streaming store narrower than a cache line leaves the line partly written in one of the
  // core's few write-combining buffers until its other parts arrive; with many output planes
  // those buffers thrash (36 planes of 16-byte stores ran ~50x slower). Stream only when every
  // store fills a whole line, or the planes are few.
  constexpr bool whole_lines = W * sizeof(T) >= 64;
  std::size_t i;
  if (stream && (whole_lines || NO <= 4)) {
    i = run_blocks<true, Op, T, Arch>(in, u, out, n);
    stream_fence<Arch>();
  } else {
    i = run_blocks<false, Op, T, Arch>(in, u, out, n);
  }
  if (i == n) return;

  // The tail runs the same loop over one register of buffers: each operation's kernel is compiled
  // into two loops only (streaming or not), not a third time for the tail, which made the ISA
  // objects a third larger and took a quarter of their compile time (tangent, SSE2: 32 s of CPU
  // against 23 s).
  const std::size_t rest = n - i;
  alignas(64) T in_buf[at_least_one<NI>][W];
  alignas(64) T out_buf[at_least_one<NO>][W];
  const T* src[at_least_one<NI>];
  T* dst[at_least_one<NO>];
  // The lanes past the batch repeat its last element: an input valid for the operation whatever
  // the operation is, so valid input raises no floating-point flag (zeros gave 0/0 in
  // quat_normalize and nine others, SIGFPE where traps are enabled). Lanes are independent, so
  // what the padding computes never reaches the real elements.
  for (std::size_t k = 0; k < NI; ++k) {
    std::memcpy(in_buf[k], in[k] + i, rest * sizeof(T));
    std::fill(in_buf[k] + rest, in_buf[k] + W, in[k][n - 1]);
    src[k] = in_buf[k];
  }
  for (std::size_t k = 0; k < NO; ++k) dst[k] = out_buf[k];
  run_blocks<false, Op, T, Arch>(src, u, dst, W);
  for (std::size_t k = 0; k < NO; ++k) std::memcpy(out[k] + i, out_buf[k], rest * sizeof(T));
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
  // Sides of 3 to 16 planes can be one array of structs (driver/structs.hpp): moved with loops of
  // constant stride when the planes are every scalar of the struct, or its first ones.
  constexpr bool in_may_be_structs = NI >= 3 && NI <= 16, out_may_be_structs = NO >= 3 && NO <= 16;
  struct_side<Arch, const T> in_s;
  struct_side<Arch, T> out_s;
  if constexpr (in_may_be_structs) {
    in_s = find_struct_side<Arch>(a.in, a.in_stride, NI);
    if (!in_s.whole && !in_s.leading()) in_s = {};
  }
  if constexpr (out_may_be_structs) {
    out_s = find_struct_side<Arch>(a.out, a.out_stride, NO);
    if (!out_s.whole && !out_s.leading()) out_s = {};
  }
  // Whole structs (no padding) stream out of an L1 tile.
  const bool stream_structs = a.stream && out_s.whole;
  alignas(64) T aos_tile[at_least_one<NO> * tile];
  // Row r of a struct side: the tile of the plane at struct offset r.
  T* in_rows[at_least_one<NI>];
  T* out_rows[at_least_one<NO>];
  for (std::size_t k = 0; k < NI; ++k) in_rows[in_s.stride ? in_s.offset[k] : k] = in_tile[k];
  for (std::size_t k = 0; k < NO; ++k) out_rows[out_s.stride ? out_s.offset[k] : k] = out_tile[k];

  for (std::size_t first = 0; first < n; first += tile) {
    const std::size_t m = std::min(tile, n - first);
    // Contiguous planes are used where they are; strided ones are gathered into the tile.
    if (in_may_be_structs && in_s.stride) {
      const T* p = in_s.base + first * in_s.stride;
      // The gather is a tight loop of loads that the hardware prefetchers, which stop at page
      // boundaries, do not keep ahead of: ask for the next tile's lines while this one is used.
      if (first + tile < n) {
        const char* next = reinterpret_cast<const char*>(p + tile * in_s.stride);
        const std::size_t bytes = std::min(tile, n - first - tile) * in_s.stride * sizeof(T);
        for (std::size_t b = 0; b < bytes; b += 64) __builtin_prefetch(next + b);
      }
      with_struct_size<NI>(in_s.stride, [&](auto S) {
        if (in_s.whole) gather_whole_structs<Arch, S()>(p, m, in_rows);
        else gather_structs<Arch, S(), NI>(p, m, in_rows);
      });
      for (std::size_t k = 0; k < NI; ++k) src[k] = in_tile[k];
    } else {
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
    }
    for (std::size_t k = 0; k < NO; ++k) dst[k] = out_stride(k) == 1 ? a.out[k] + first : out_tile[k];
    if (out_may_be_structs && out_s.stride)
      for (std::size_t k = 0; k < NO; ++k) dst[k] = out_tile[k];
    run_contiguous<Op, T, Arch>(src, a.uniform, dst, m);
    if (out_may_be_structs && out_s.stride) {
      T* p = out_s.base + first * out_s.stride;
      with_struct_size<NO>(out_s.stride, [&](auto S) {
        if (!out_s.whole) return scatter_structs<Arch, S(), NO>(out_rows, m, p);
        if constexpr (S() == NO) {
          if (!stream_structs) return scatter_whole_structs<Arch, S()>(out_rows, m, p);
          scatter_whole_structs<Arch, S()>(out_rows, m, aos_tile);
          copy_streaming<Arch>(aos_tile, S() * m, p);
        }
      });
      continue;
    }
    for (std::size_t k = 0; k < NO; ++k) {
      const std::size_t s = out_stride(k);
      if (s == 1) continue;
      T* p = a.out[k] + first * s;
      for (std::size_t j = 0; j < m; ++j) p[j * s] = out_tile[k][j];
    }
  }
  if (stream_structs) stream_fence<Arch>();
}

// A plane_copy operation between one array of structs and contiguous SoA planes: the structs
// transposed straight into (or out of) the planes, a tile at a time, with no kernel and no staging
// copy. Output plane k is input plane Op::source_of(k), or the constant Op::constant_of(k) where
// that is negative (the bottom row of a 4x4 matrix). Input scalars no output takes are gathered
// into a scratch row. A large array of whole structs streams out through an L1 tile.
template <class Op>
constexpr bool sources_are_distinct() {
  for (std::size_t i = 0; i < Op::outputs; ++i)
    for (std::size_t j = i + 1; j < Op::outputs; ++j)
      if (Op::source_of(i) >= 0 && Op::source_of(i) == Op::source_of(j)) return false;
  return true;
}

template <class Op, class T, class Arch>
bool run_struct_copy(const batch_args<T>& a, std::size_t n) {
  constexpr std::size_t NI = Op::inputs, NO = Op::outputs;
  constexpr std::size_t tile = 1024;
  static_assert(sources_are_distinct<Op>(), "each input plane goes to one output plane at most");
  if constexpr (NI >= 3 && NI <= 16) {
    const auto in_s = find_struct_side<Arch>(a.in, a.in_stride, NI);
    if (in_s.stride && (in_s.whole || in_s.leading()) && !a.out_stride) {
      alignas(64) T scratch[tile];
      T* rows[NI];
      for (std::size_t k = 0; k < NI; ++k) rows[in_s.offset[k]] = scratch;
      for (std::size_t o = 0; o < NO; ++o)
        if (Op::source_of(o) >= 0) rows[in_s.offset[Op::source_of(o)]] = a.out[o];
      with_struct_size<NI>(in_s.stride, [&](auto S) {
        for (std::size_t first = 0; first < n; first += tile) {
          const std::size_t m = std::min(tile, n - first);
          T* r[NI];
          for (std::size_t c = 0; c < NI; ++c) r[c] = rows[c] == scratch ? scratch : rows[c] + first;
          if (in_s.whole) gather_whole_structs<Arch, S()>(in_s.base + first * S(), m, r);
          else gather_structs<Arch, S(), NI>(in_s.base + first * S(), m, r);
        }
      });
      for (std::size_t o = 0; o < NO; ++o)
        if (Op::source_of(o) < 0) std::fill(a.out[o], a.out[o] + n, T(Op::constant_of(o)));
      return true;
    }
  }
  if constexpr (NO >= 3 && NO <= 16) {
    const auto out_s = find_struct_side<Arch>(a.out, a.out_stride, NO);
    if (out_s.whole && !a.in_stride) {
      // Constant outputs come from rows of their constant, at most four of them.
      alignas(64) T constants[4][tile];
      const T* rows[NO];
      std::size_t n_constants = 0;
      for (std::size_t o = 0; o < NO; ++o) {
        if (Op::source_of(o) >= 0) {
          rows[out_s.offset[o]] = a.in[Op::source_of(o)];
          continue;
        }
        if (n_constants == 4) return false;
        std::fill(constants[n_constants], constants[n_constants] + tile, T(Op::constant_of(o)));
        rows[out_s.offset[o]] = constants[n_constants++];
      }
      auto is_constant = [&](const T* r) { return r >= constants[0] && r < constants[0] + 4 * tile; };
      const bool stream = a.stream;
      with_struct_size<NO>(out_s.stride, [&](auto S) {
        if constexpr (S() == NO) {
          alignas(64) T aos_tile[S() * tile];
          for (std::size_t first = 0; first < n; first += tile) {
            const std::size_t m = std::min(tile, n - first);
            const T* r[NO];
            for (std::size_t c = 0; c < NO; ++c) r[c] = is_constant(rows[c]) ? rows[c] : rows[c] + first;
            T* p = out_s.base + first * S();
            if (stream) {
              scatter_whole_structs<Arch, S()>(r, m, aos_tile);
              copy_streaming<Arch>(aos_tile, S() * m, p);
            } else {
              scatter_whole_structs<Arch, S()>(r, m, p);
            }
          }
        }
      });
      if (stream) stream_fence<Arch>();
      return true;
    }
  }
  return false;
}

// The scalars after x y z of n structs of s scalars, copied from in to out (batch_args::whole_structs).
template <class Arch, class T>
void copy_struct_tails(const T* in, T* out, std::size_t n, std::size_t s) {
  if (in == out || s <= 3) return;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 3; c < s; ++c) out[i * s + c] = in[i * s + c];
}

// An affine_xyz operation on one array of xyz structs of S scalars, read and written in place of
// its layout (driver/affine_structs.hpp). The first struct or more (up to where the output is
// register-aligned, so that large calls can stream) and the last partial period plus one struct
// go through the staged path: the direct loads reach two scalars either side of their periods.
// Whole: 16-byte points whose padding is copied (batch_args::whole_structs), so they stream too.
template <class Op, class T, class Arch, std::size_t S, bool Whole>
void run_affine_structs(const batch_args<T>& a, std::size_t n) {
  using K = affine_structs<T, Arch, S>;
  constexpr std::size_t W = K::W;
  auto staged = [&](std::size_t first, std::size_t count) {
    if (count == 0) return;
    const T* in[3];
    T* out[3];
    for (std::size_t k = 0; k < 3; ++k) {
      in[k] = a.in[k] + first * S;
      out[k] = a.out[k] + first * S;
    }
    run_staged<Op, T, Arch>(batch_args<T>{in, a.in_stride, a.uniform, out, a.out_stride, false}, count);
    if constexpr (Whole) copy_struct_tails<Arch>(in[0], out[0], count, S);
  };
  std::size_t head = 1;
  const bool stream = a.stream && (S == 3 || Whole);
  if (stream)
    while (reinterpret_cast<std::uintptr_t>(a.out[0] + head * S) % (W * sizeof(T)) != 0 && head < W) ++head;
  if (n < head + K::structs + 1) {
    staged(0, n);
    return;
  }
  const std::size_t periods = (n - head - 1) / K::structs;
  staged(0, head);
  const K map(a.uniform, Op::uniforms == 12 ? a.uniform + 9 : nullptr);
  const T* p = a.in[0] + head * S;
  T* q = a.out[0] + head * S;
  if (stream && reinterpret_cast<std::uintptr_t>(q) % (W * sizeof(T)) == 0) {
    map.template run<true, true, Whole>(p, q, periods);
    stream_fence<Arch>();
  } else if (a.stream) {
    map.template run<false, true, Whole>(p, q, periods);
  } else {
    map.template run<false, false, Whole>(p, q, periods);
  }
  const std::size_t done = head + periods * K::structs;
  staged(done, n - done);
}

template <class Op, class T, class Arch>
void run_batch(const batch_args<T>& a, std::size_t n) {
  if (!a.in_stride && !a.out_stride) {
    run_contiguous<Op, T, Arch>(a.in, a.uniform, a.out, n, a.stream);
    return;
  }
  if constexpr (std::is_base_of_v<plane_copy, Op>)
    if (run_struct_copy<Op, T, Arch>(a, n)) return;
  if constexpr (std::is_base_of_v<affine_xyz, Op>) {
    const auto in_s = find_struct_side<Arch>(a.in, a.in_stride, 3);
    const auto out_s = find_struct_side<Arch>(a.out, a.out_stride, 3);
    const std::size_t s = in_s.stride;
    // x y z in order and the same struct size on both sides; the output is either the input
    // itself or apart from it (checked_call rejects partial overlap).
    if (in_s.is_xyz() && out_s.is_xyz() && s == out_s.stride) {
      if (s == 3) return run_affine_structs<Op, T, Arch, 3, false>(a, n);
      if constexpr (affine_structs<T, Arch, 4>::supported)
        if (s == 4)
          return a.whole_structs ? run_affine_structs<Op, T, Arch, 4, true>(a, n)
                                 : run_affine_structs<Op, T, Arch, 4, false>(a, n);
    }
    if (a.whole_structs) {
      run_staged<Op, T, Arch>(a, n);
      copy_struct_tails<Arch>(a.in[0], a.out[0], n, a.in_stride[0]);
      return;
    }
  }
  run_staged<Op, T, Arch>(a, n);
}

}  // namespace rigidbatch::detail
