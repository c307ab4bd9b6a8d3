#pragma once
// Register kernel: sin(t/2)/t and cos(t/2) from t^2, the values behind Rodrigues' formula, the
// quaternion of a rotation vector and the SE(3) Jacobians.
#include <cstddef>

#include "simd/math.hpp"
#include "simd/series.hpp"

namespace rigidbatch::detail {

// Taylor coefficients (-1)^k / (2k + offset)! for k = 0..N-1: offset 1 gives sin(x)/x, offset 0
// cos(x), both as polynomials in h = x^2.
template <class T, std::size_t N, int offset>
struct even_series {
  T c[N];
  constexpr even_series() : c() {
    long double f = 1;  // (2k + offset)!
    for (int i = 2; i <= offset; ++i) f *= i;
    for (std::size_t k = 0; k < N; ++k) {
      c[k] = static_cast<T>((k % 2 ? -1.0L : 1.0L) / f);
      f *= static_cast<long double>((2 * k + offset + 1) * (2 * k + offset + 2));
    }
  }
};

// Terms kept, for h = x^2: the first dropped term is below 1e-9 relative (float) or 1e-18
// (double) over the range each series serves: sin(x)/x for x <= pi/2 (h <= 2.47), cos(x) and
// sin(d)/d for x, d <= pi/4 (h <= 0.617).
template <class T> struct half_angle_terms;
template <> struct half_angle_terms<float> { static constexpr std::size_t sinc = 7, sinc_quarter = 5, cos_quarter = 6; };
template <> struct half_angle_terms<double> { static constexpr std::size_t sinc = 11, sinc_quarter = 9, cos_quarter = 9; };

template <class B>
struct half_angle_values {
  B s_over_t;  // sin(t/2) / t, limit 1/2 at t = 0
  B c;         // cos(t/2)
};

// For t <= pi, series in h = (t/2)^2: no range reduction, exact limits at t = 0 and no
// cancellation for small t. cos(x) comes from its own series only for x <= pi/4; above, where
// cos x -> 0 as t -> pi and an alternating series in h would leave it an absolute error of a few
// ulp of 1, it is sin(pi/2 - x), with pi/2 - x formed exactly in two parts. Lanes with t > pi
// (past the injectivity radius) take sin/cos with range reduction. The branches only skip work no
// lane needs: each lane's result depends on that lane alone.
template <class B>
RB_KERNEL half_angle_values<B> half_angle(const B& theta2) {
  using T = typename B::value_type;
  using terms = half_angle_terms<T>;
  static constexpr even_series<T, terms::sinc, 1> sinc_series{};
  static constexpr even_series<T, terms::sinc_quarter, 1> sinc_quarter_series{};
  static constexpr even_series<T, terms::cos_quarter, 0> cos_quarter_series{};
  constexpr T quarter_pi2 = T(2.4674011002723396547086L);      // (pi/2)^2
  constexpr T sixteenth_pi2 = T(0.61685027506808491367715L);   // (pi/4)^2
  // pi/2 = pio2_hi + pio2_lo with pio2_hi = pi/2 rounded to T; pio2_hi - x is exact for
  // x in [pi/4, pi/2] (Sterbenz), so d carries pi/2 - x to full precision.
  constexpr long double pio2 = 1.5707963267948966192313L;
  constexpr T pio2_hi = static_cast<T>(pio2);
  constexpr T pio2_lo = static_cast<T>(pio2 - static_cast<long double>(pio2_hi));

  const B h = B(T(0.25)) * theta2;
  B s_over_t = B(T(0.5)) * horner(sinc_series, h);
  B c = horner(cos_quarter_series, h);
  const auto upper = h > B(sixteenth_pi2);
  if (xsimd::any(upper)) {
    const B x = sqrt(h);
    const B d = (B(pio2_hi) - x) + B(pio2_lo);
    c = select(upper, d * horner(sinc_quarter_series, d * d), c);
  }
  const auto far = h > B(quarter_pi2);
  if (xsimd::any(far)) {
    const B theta = sqrt(theta2);
    const auto sc = sincos(B(T(0.5)) * theta);
    s_over_t = select(far, sc.first / select(far, theta, B(T(1))), s_over_t);
    c = select(far, sc.second, c);
  }
  return {s_over_t, c};
}

}  // namespace rigidbatch::detail
