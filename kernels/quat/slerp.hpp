#pragma once
// Register kernel: spherical linear interpolation between unit quaternions.
#include "quat/half_angles.hpp"
#include "simd/atan2.hpp"

namespace rigidbatch::detail {

// sin(t a) / sin(a) for a below the small-angle threshold: t (1 + (1 - t^2) a^2/6 (1 + (7 - 3t^2) a^2/60)),
// the series to a^4; the next term is below rounding there.
template <class B>
RB_KERNEL B sin_ratio_series(const B& t, const B& a2) {
  const B t2 = t * t;
  const B inner = fma(fnma(B(3), t2, B(7)), a2 * B(1.0 / 60), B(1));
  return t * fma((B(1) - t2) * a2 * B(1.0 / 6), inner, B(1));
}

// q = k0 q0 + k1 q1' with q1' = +-q1 on the shorter arc (q0 . q1' >= 0) and the angle a between
// q0 and q1' taken as 2 atan2(|q0 - q1'|, |q0 + q1'|), accurate for small and large a alike:
//   k1 = sin(t a) / sin(a),   k0 = sin((1 - t) a) / sin(a) = cos(t a) - cos(a) k1.
// Below the threshold (a^6 terms under rounding) k1 comes from its series, so a = 0 gives the
// linear interpolation instead of 0/0.
template <class B>
RB_KERNEL void quat_slerp(const B* q0, const B* q1, const B& t, B* q) {
  using T = typename B::value_type;
  const B d = fma(q0[0], q1[0], fma(q0[1], q1[1], fma(q0[2], q1[2], q0[3] * q1[3])));
  const B sign = select(d < B(0), B(-1), B(1));
  B p[4], m2(0), p2(0);
  RB_UNROLL for (int k = 0; k < 4; ++k) {
    p[k] = q1[k] * sign;
    const B dm = q0[k] - p[k], dp = q0[k] + p[k];
    m2 = fma(dm, dm, m2);
    p2 = fma(dp, dp, p2);
  }
  const B nm = sqrt(m2), np = sqrt(p2);
  const B half = fast_atan2(nm, np);
  const B a = half + half;
  // |q0 - q1'|^2 + |q0 + q1'|^2 = 4 for unit inputs: sin a and cos a from the same two norms.
  const B inv4 = B(1) / (m2 + p2);
  const B sin_a = B(2) * (nm * np) * inv4;
  const B cos_a = (p2 - m2) * inv4;
  const auto [s, c] = sincos_full(t * a);
  const B threshold(sizeof(T) == 4 ? T(0.05) : T(1e-3));
  const auto small = a < threshold;
  const B k1 = select(small, sin_ratio_series(t, a * a), s / select(small, B(1), sin_a));
  const B k0 = fnma(cos_a, k1, c);
  B all[9];
  RB_UNROLL for (int k = 0; k < 4; ++k) all[k] = q0[k], all[4 + k] = q1[k];
  all[8] = t;
  const B poison = nonfinite_poison(all, 9);
  RB_UNROLL for (int k = 0; k < 4; ++k) q[k] = fma(k0, q0[k], fma(k1, p[k], poison));
}

}  // namespace rigidbatch::detail
