#pragma once
// Register kernel: sin(t/2)/t and cos(t/2) from t^2, the values behind Rodrigues' formula, the
// quaternion of a rotation vector and the SE(3) Jacobians.
#include <cstddef>

#include "simd/math.hpp"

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

template <class B, class Series>
RB_KERNEL B horner(const Series& s, const B& h) {
  constexpr std::size_t n = sizeof(s.c) / sizeof(s.c[0]);
  B p(s.c[n - 1]);
  RB_UNROLL for (std::size_t j = 2; j <= n; ++j) p = fma(p, h, B(s.c[n - j]));
  return p;
}

// Terms kept: for x = t/2 <= pi/2 (h <= 2.47) the first dropped term is below 1e-9 relative (float)
// or 1e-18 (double).
template <class T> struct half_angle_terms;
template <> struct half_angle_terms<float> { static constexpr std::size_t sinc = 7, cos = 8; };
template <> struct half_angle_terms<double> { static constexpr std::size_t sinc = 11, cos = 12; };

template <class B>
struct half_angle_values {
  B s_over_t;  // sin(t/2) / t, limit 1/2 at t = 0
  B c;         // cos(t/2)
};

// For t <= pi, series in h = t^2/4 with no division, square root or range reduction, exact limits
// at t = 0 and no cancellation for small t. Lanes with t > pi (rotation vectors past the
// injectivity radius) take sin/cos with range reduction; that path runs only for registers that
// hold such a lane, and each lane's result depends on that lane alone.
template <class B>
RB_KERNEL half_angle_values<B> half_angle(const B& theta2) {
  using T = typename B::value_type;
  static constexpr even_series<T, half_angle_terms<T>::sinc, 1> sinc_series{};
  static constexpr even_series<T, half_angle_terms<T>::cos, 0> cos_series{};
  constexpr T quarter_pi2 = T(2.4674011002723396547086L);  // (pi/2)^2

  const B h = B(T(0.25)) * theta2;
  B s_over_t = B(T(0.5)) * horner(sinc_series, h);
  B c = horner(cos_series, h);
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
