#pragma once
// Arrays of xyz structs (packed xyz: S = 3; 16-byte points: S = 4) under one affine map
// q = A p + b (operations tagged affine_xyz, driver/op_shape.hpp), computed in the array's own
// layout: no staging tiles, no shuffles, only unaligned loads and fused multiply-adds.
//
// Scalar j of the array is component c = j mod S of its struct, and its result (c < 3) is
//   fma(A[c][0], p[j - c], fma(A[c][1], p[j - c + 1], fma(A[c][2], p[j - c + 2], b[c])))
// exactly as the SoA kernel computes it. So a register of results is built from the five
// registers p[j + d], d = 2, 1, 0, -1, -2 (lane by lane, z, y and x sit at d = 2 - c, 1 - c and
// -c), each fused in only in the lanes where that d names a component of the lane's own struct.
// Selects, not zero coefficients, leave the other lanes alone: 0 * NaN would carry one bad point
// into its neighbours. The lane pattern repeats every lcm(W, S) scalars (a "period" of V
// registers), so one call needs 5V coefficient registers and 4V masks.
//
// The loads reach two scalars either side of each period: callers keep one struct before the
// first period and one after the last inside the array. A period is loaded whole before any of
// it is stored, so q may be p (in place). The padding of 16-byte points (c = 3) is either copied
// from the input (Whole: whole registers are stored, and can stream) or never written (masked
// stores, simd/masked_store.hpp, which SSE lacks).
#include <algorithm>
#include <cstddef>
#include <numeric>

#include "simd/masked_store.hpp"
#include "simd/math.hpp"
#include "simd/stream_store.hpp"

namespace rigidbatch::detail {

template <class T, class Arch, std::size_t S>
class affine_structs {
 public:
  using B = xsimd::batch<T, Arch>;
  using M = xsimd::batch_bool<T, Arch>;
  static constexpr std::size_t W = B::size;
  static constexpr std::size_t period = std::lcm(W, S);  // scalars
  static constexpr std::size_t V = period / W;            // registers per period
  static constexpr std::size_t structs = period / S;      // structs per period
  // 16-byte points only where there are masked stores (AVX, AVX-512): on SSE, whose selects take
  // three instructions each, the staged path was faster even with the padding copied (f64 SSE2,
  // 16 Ki points: 34 us staged against 81 us here).
  static constexpr bool supported = S == 3 || (S == 4 && has_masked_store<Arch>);

  // A: 9 scalars, row-major; b: 3 scalars, or null for b = -0. Broadcasts blended by lane masks
  // that are compile-time tables: no lane-by-lane stores, which would stall on store forwarding.
  affine_structs(const T* A, const T* b) {
    for (std::size_t v = 0; v < V; ++v) {
      M is[3];  // lanes holding component c
      for (int c = 0; c < 3; ++c) is[c] = B::load_aligned(tables.component[v][c]) != B(0);
      const T zero(0), minus_zero(-0.0);
      bias_[v] = select(is[0], B(b ? b[0] : minus_zero),
                        select(is[1], B(b ? b[1] : minus_zero), select(is[2], B(b ? b[2] : minus_zero), B(zero))));
      for (int i = 0; i < 5; ++i) {
        const int d = 2 - i;
        // Row c's coefficient of component c + d; clamped where the lane has no such term (its
        // mask is off, so the value is never used).
        auto at = [&](int c) { return B(A[3 * c + std::min(2, std::max(0, c + d))]); };
        coef_[v][i] = select(is[0], at(0), select(is[1], at(1), at(2)));
        use_[v][i] = B::load_aligned(tables.use[v][i]) != B(0);
      }
    }
  }

  // `periods` whole periods from p to q; p and q point at a struct with one more on either side.
  // Stream: q is register-aligned and the output large (simd/stream_store.hpp).
  // Large: the array is far larger than the caches; its lines are prefetched well ahead, as the
  // SoA driver does (driver/run_batch.hpp).
  // Whole: padding lanes are stored with the input's padding (S = 4).
  template <bool Stream, bool Large, bool Whole>
  void run(const T* p, T* q, std::size_t periods) const {
    constexpr std::size_t ahead = 8192 / sizeof(T);
    constexpr std::size_t line = 64 / sizeof(T);
    for (std::size_t k = 0; k < periods; ++k, p += period, q += period) {
      if constexpr (Large)
        RB_UNROLL for (std::size_t b = 0; b < period; b += line) __builtin_prefetch(p + ahead + b);
      B x[V][5];
      RB_UNROLL for (std::size_t v = 0; v < V; ++v)
        RB_UNROLL for (int i = 0; i < 5; ++i) x[v][i] = B::load_unaligned(p + v * W + (2 - i));
      B y[V];
      RB_UNROLL for (std::size_t v = 0; v < V; ++v) {
        y[v] = bias_[v];
        // d = 0 is a component of every data lane; padding lanes are not stored.
        RB_UNROLL for (int i = 0; i < 5; ++i) {
          const B t = fma(coef_[v][i], x[v][i], y[v]);
          y[v] = i == 2 ? t : select(use_[v][i], t, y[v]);
        }
      }
      RB_UNROLL for (std::size_t v = 0; v < V; ++v) {
        if constexpr (S == 4 && Whole) y[v] = select(data_lanes(v), y[v], x[v][2]);  // x[v][2]: d = 0
        if constexpr (S == 4 && !Whole) store_masked(y[v], data_lanes(v), q + v * W);
        else if constexpr (Stream) store_stream(y[v], q + v * W);
        else y[v].store_unaligned(q + v * W);
      }
    }
  }

 private:
  // Lanes of register v that hold x, y or z (use at d = 0).
  M data_lanes(std::size_t v) const { return use_[v][2]; }

  // Per lane of each register of a period, 1 where the lane holds component c, and 1 where the
  // lane has the term at d = 2 - i (d names a component of its own struct).
  struct lane_tables {
    alignas(64) T component[V][3][W];
    alignas(64) T use[V][5][W];
  };
  static constexpr lane_tables make_tables() {
    lane_tables t{};
    for (std::size_t v = 0; v < V; ++v)
      for (std::size_t l = 0; l < W; ++l) {
        const int c = static_cast<int>((v * W + l) % S);
        for (int k = 0; k < 3; ++k) t.component[v][k][l] = c == k ? T(1) : T(0);
        for (int i = 0; i < 5; ++i) {
          const int d = 2 - i;
          t.use[v][i][l] = c < 3 && c + d >= 0 && c + d < 3 ? T(1) : T(0);
        }
      }
    return t;
  }
  static constexpr lane_tables tables = make_tables();

  B coef_[V][5];
  M use_[V][5];
  B bias_[V];
};

}  // namespace rigidbatch::detail
