#pragma once
// Register kernel: the block Q(rho, phi) that couples translation and rotation in the left and
// right Jacobians of SE(3) (Barfoot's formula), in a form with no 3x3 matrix products.
#include "se3/cross.hpp"
#include "tangent/coefficients.hpp"

namespace rigidbatch::detail {

// Taylor coefficients (-1)^k (k + 1) / (2k + 5)! of c3 below.
template <class T, std::size_t N>
struct c3_series {
  T c[N];
  constexpr c3_series() : c() {
    long double f = 120;  // (2k + 5)!
    for (std::size_t k = 0; k < N; ++k) {
      c[k] = static_cast<T>((k % 2 ? -1.0L : 1.0L) * static_cast<long double>(k + 1) / f);
      f *= static_cast<long double>((2 * k + 6) * (2 * k + 7));
    }
  }
};

// With P = hat(rho), W = hat(phi), t = |phi|, Barfoot's
//   Q = P/2 + c (WP + PW + WPW) + c2 (WWP + PWW - 3 WPW) + c3 (WPWW + WWPW),
//   c2 = (t^2 + 2 cos t - 2)/(2 t^4) = (1/2 - b)/t^2,  c3 = (2t - 3 sin t + t cos t)/(2 t^5)
//      = (c2 + 3 (c - 1/6)/t^2)/2,
// reduces with hat(a) hat(b) = b a^T - (a.b) I, W phi = 0 and s = phi.rho to
//   Q = hat(b rho + (2 c2 - c) s phi) + c (rho phi^T + phi rho^T) - 2 c3 s phi phi^T - 2 s (c - c3 t^2) I,
// and Q(-rho, -phi), the block of the right Jacobian, is the same with the skew part negated. The
// diagonal is written as -2 c sum_{m != i} rho_m phi_m + 2 c3 s sum_{m != i} phi_m^2, which does
// not cancel. c2 and c3 come from their series below t^2 = 1 (coefficients.hpp: their closed
// forms cancel like c's, and multiply terms of size t^2 |rho| and t^3 |rho|).
template <bool Right, class B>
RB_KERNEL void se3_q_block(const B* rho, const B* phi, const jacobian_coefficients<B>& k, B* Q) {
  using T = typename B::value_type;
  static constexpr even_series<T, jacobian_terms<T>::n, 4> c2_series{};
  static constexpr c3_series<T, jacobian_terms<T>::n> c3_terms{};
  const auto small = k.theta2 < B(jacobian_series_theta2<T>);
  const B t2 = select(small, B(T(1)), k.theta2);
  const B c2_closed = (B(T(0.5)) - k.b) / t2;
  const B c3_closed = B(T(0.5)) * fma(B(T(3)), (k.c - B(T(1) / T(6))) / t2, c2_closed);
  const B c2 = select(small, horner(c2_series, k.theta2), c2_closed);
  const B c3 = select(small, horner(c3_terms, k.theta2), c3_closed);

  const B s = fma(rho[0], phi[0], fma(rho[1], phi[1], rho[2] * phi[2]));
  const B e = fms(B(T(2)), c2, k.c) * s;  // (2 c2 - c) s
  B u[3];
  RB_UNROLL for (int i = 0; i < 3; ++i) u[i] = fma(k.b, rho[i], e * phi[i]);
  if constexpr (Right) RB_UNROLL for (int i = 0; i < 3; ++i) u[i] = negated(u[i]);
  const B m = B(T(2)) * c3 * s;  // 2 c3 s
  const B two_c = B(T(2)) * k.c;
  const B rp[3] = {rho[0] * phi[0], rho[1] * phi[1], rho[2] * phi[2]};
  const B pp[3] = {phi[0] * phi[0], phi[1] * phi[1], phi[2] * phi[2]};
  RB_UNROLL for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, l = (i + 2) % 3;
    Q[4 * i] = fms(m, pp[j] + pp[l], two_c * (rp[j] + rp[l]));
  }
  // Off the diagonal: c (rho_i phi_j + phi_i rho_j) - m phi_i phi_j, plus hat(u).
  RB_UNROLL for (int i = 0; i < 3; ++i)
    RB_UNROLL for (int j = i + 1; j < 3; ++j) {
      const B sym = fms(k.c, fma(rho[i], phi[j], phi[i] * rho[j]), m * (phi[i] * phi[j]));
      const B w = u[3 - i - j];  // hat(u)_ij = -u_l for (i, j) = (0, 1), (1, 2), (2, 0) order
      const bool plus = (j - i == 2);  // (0, 2): +u_1; (0, 1): -u_2; (1, 2): -u_0
      Q[3 * i + j] = plus ? sym + w : sym - w;
      Q[3 * j + i] = plus ? sym - w : sym + w;
    }
}

}  // namespace rigidbatch::detail
