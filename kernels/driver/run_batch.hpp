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
// Affine maps of xyz structs (one pose for a cloud) skip the tiles: driver/affine_structs.hpp.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "dispatch/table.hpp"
#include "driver/affine_structs.hpp"
#include "driver/op_shape.hpp"
#include "simd/math.hpp"
#include "simd/stream_store.hpp"

namespace rigidbatch::detail {

template <std::size_t N>
constexpr std::size_t at_least_one = N == 0 ? 1 : N;

// Elements ahead of the current block that large calls prefetch, per plane (2 KiB).
template <class T>
constexpr std::size_t prefetch_distance = 2048 / sizeof(T);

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
    if constexpr (Stream) {
      // Large calls: fetch each input plane well ahead. A compute-heavy kernel (so3_log) fills
      // the out-of-order window with arithmetic before the hardware prefetchers have ramped up.
      RB_UNROLL for (std::size_t k = 0; k < NI; ++k) __builtin_prefetch(src[k] + i + prefetch_distance<T>);
    }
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

// xyz structs of S scalars (packed xyz: 3, 16-byte points: 4) to and from three SoA rows. With S
// a constant the compiler vectorises these with permutes: the general strided loops below run
// element by element and cost several times the kernel itself.
// Like everything compiled per ISA, these are templates on the arch, so that each ISA object has
// its own copy (tests/objects/isa_weak_symbols_are_private.sh).
template <class Arch, std::size_t S, class T>
void gather_xyz(const T* p, std::size_t m, T* x, T* y, T* z) {
  for (std::size_t j = 0; j < m; ++j) {
    x[j] = p[S * j];
    y[j] = p[S * j + 1];
    z[j] = p[S * j + 2];
  }
}
template <class Arch, std::size_t S, class T>
void scatter_xyz(const T* x, const T* y, const T* z, std::size_t m, T* p) {
  for (std::size_t j = 0; j < m; ++j) {
    p[S * j] = x[j];
    p[S * j + 1] = y[j];
    p[S * j + 2] = z[j];
  }
}

// dst[0, count) = src[0, count) (src register-aligned): streaming stores where dst is
// register-aligned, plain ones for the rest.
template <class Arch, class T>
void copy_streaming(const T* src, std::size_t count, T* dst) {
  using B = xsimd::batch<T, Arch>;
  constexpr std::size_t W = B::size;
  std::size_t i = 0;
  if (reinterpret_cast<std::uintptr_t>(dst) % (W * sizeof(T)) == 0)
    for (; i + W <= count; i += W) store_stream(B::load_aligned(src + i), dst + i);
  std::memcpy(dst + i, src + i, (count - i) * sizeof(T));
}

// The stride of a side whose planes are x, y, z of one array of structs of 3 or 4 scalars
// (plane k at base + k, all with one stride), else 0.
template <class Arch, class P>
std::size_t xyz_struct_stride(P const* planes, const std::size_t* strides, std::size_t count) {
  if (count != 3 || !strides) return 0;
  const std::size_t s = strides[0];
  if (s != 3 && s != 4) return 0;
  for (std::size_t k = 1; k < 3; ++k)
    if (strides[k] != s || planes[k] != planes[0] + k) return 0;
  return s;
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
  const std::size_t in_xyz = xyz_struct_stride<Arch>(a.in, a.in_stride, NI);
  const std::size_t out_xyz = xyz_struct_stride<Arch>(a.out, a.out_stride, NO);
  // Packed xyz output streams out of an L1 tile when the array starts 64-byte aligned (every tile
  // then starts register-aligned: tiles are whole registers of structs).
  const bool stream_xyz =
      a.stream && out_xyz == 3 && reinterpret_cast<std::uintptr_t>(a.out[0]) % 64 == 0;
  // Packed xyz output of a large call: interleaved in L1 first, then streamed out whole.
  alignas(64) T aos_tile[3 * tile];

  for (std::size_t first = 0; first < n; first += tile) {
    const std::size_t m = std::min(tile, n - first);
    // Contiguous planes are used where they are; strided ones are gathered into the tile.
    if (in_xyz) {
      const T* p = a.in[0] + first * in_xyz;
      // The gather is a tight loop of loads that the hardware prefetchers, which stop at page
      // boundaries, do not keep ahead of: ask for the next tile's lines while this one is used.
      if (first + tile < n) {
        const char* next = reinterpret_cast<const char*>(p + tile * in_xyz);
        const std::size_t bytes = std::min(tile, n - first - tile) * in_xyz * sizeof(T);
        for (std::size_t b = 0; b < bytes; b += 64) __builtin_prefetch(next + b);
      }
      if (in_xyz == 3) gather_xyz<Arch, 3>(p, m, in_tile[0], in_tile[1 % NI], in_tile[2 % NI]);
      else gather_xyz<Arch, 4>(p, m, in_tile[0], in_tile[1 % NI], in_tile[2 % NI]);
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
    for (std::size_t k = 0; k < NO; ++k)
      dst[k] = (!out_xyz && out_stride(k) == 1) ? a.out[k] + first : out_tile[k];
    run_contiguous<Op, T, Arch>(src, a.uniform, dst, m);
    if (out_xyz) {
      T* p = a.out[0] + first * out_xyz;
      if (stream_xyz) {
        scatter_xyz<Arch, 3>(out_tile[0], out_tile[1 % NO], out_tile[2 % NO], m, aos_tile);
        copy_streaming<Arch>(aos_tile, 3 * m, p);
      } else if (out_xyz == 3) {
        scatter_xyz<Arch, 3>(out_tile[0], out_tile[1 % NO], out_tile[2 % NO], m, p);
      } else {
        scatter_xyz<Arch, 4>(out_tile[0], out_tile[1 % NO], out_tile[2 % NO], m, p);
      }
      continue;
    }
    for (std::size_t k = 0; k < NO; ++k) {
      const std::size_t s = out_stride(k);
      if (s == 1) continue;
      T* p = a.out[k] + first * s;
      for (std::size_t j = 0; j < m; ++j) p[j * s] = out_tile[k][j];
    }
  }
  if (stream_xyz) stream_fence<Arch>();
}

// An affine_xyz operation on one array of xyz structs of S scalars, read and written in place of
// its layout (driver/affine_structs.hpp). The first struct or more (up to where the output is
// register-aligned, so that large calls can stream) and the last partial period plus one struct
// go through the staged path: the direct loads reach two scalars either side of their periods.
template <class Op, class T, class Arch, std::size_t S>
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
  };
  std::size_t head = 1;
  const bool stream = a.stream && S == 3;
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
    map.template run<true, true>(p, q, periods);
    stream_fence<Arch>();
  } else if (a.stream) {
    map.template run<false, true>(p, q, periods);
  } else {
    map.template run<false, false>(p, q, periods);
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
  if constexpr (std::is_base_of_v<affine_xyz, Op>) {
    const std::size_t s = xyz_struct_stride<Arch>(a.in, a.in_stride, 3);
    // Same struct size on both sides, and the output either the input itself or apart from it
    // (checked_call rejects partial overlap).
    if (s != 0 && s == xyz_struct_stride<Arch>(a.out, a.out_stride, 3)) {
      if (s == 3) return run_affine_structs<Op, T, Arch, 3>(a, n);
      if constexpr (affine_structs<T, Arch, 4>::supported)
        if (s == 4) return run_affine_structs<Op, T, Arch, 4>(a, n);
    }
  }
  run_staged<Op, T, Arch>(a, n);
}

}  // namespace rigidbatch::detail
