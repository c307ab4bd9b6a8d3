#pragma once
// Register kernels: exp and log of SE(3), twist coordinates xi theta = (rho, phi) <-> pose (R, p).
#include "so3/log.hpp"
#include "so3/rodrigues.hpp"
#include "se3/cross.hpp"

namespace rigidbatch::detail {

// Below theta^2 = 0.01 the closed forms of c and d divide a cancelling difference by theta^2; their
// series, truncated after the theta^6 term, are used there instead. The first dropped term is
// theta^8/11! = 2.5e-16 for c (1.5e-15 relative to c = 1/6) and theta^8/47900160 = 2.1e-16 for d
// (2.5e-15 relative to d = 1/12); c and d multiply hat(phi)^2 x, of size theta^2 |x|, so the
// truncation moves the translation by below 3e-18 relative to |x|: far under double's rounding.
template <class T>
constexpr T se3_series_theta2 = T(0.01);

// q = x + a (phi x x) + c phi x (phi x x): the common shape of J x and J^{-1} x.
template <class B>
RB_KERNEL void se3_jacobian_apply(const B* phi, const B& a, const B& c, const B* x, B* q) {
  B w[3], u[3];
  cross3(phi, x, w);
  cross3(phi, w, u);
  RB_UNROLL for (int k = 0; k < 3; ++k) q[k] = fma(c, u[k], fma(a, w[k], x[k]));
}

// d = (1 - (theta/2) cot(theta/2))/theta^2, the coefficient of hat(phi)^2 in J^{-1} = I - hat(phi)/2 +
// d hat(phi)^2. From the half-angle values, (theta/2) cot(theta/2) = cos(theta/2) / (2 sin(theta/2)/theta),
// finite up to theta = pi (and below 2 pi, where sin(theta/2) vanishes).
template <class B>
RB_KERNEL B se3_inverse_jacobian_d(const rodrigues_coefficients<B>& k) {
  using T = typename B::value_type;
  const auto small = k.theta2 < B(se3_series_theta2<T>);
  const B t2 = k.theta2;
  const B series = fma(fma(fma(B(T(1) / T(1209600)), t2, B(T(1) / T(30240))), t2, B(T(1) / T(720))), t2,
                       B(T(1) / T(12)));
  const B half_cot = k.c / (B(2) * k.s_over_t);
  return select(small, series, (B(1) - half_cot) / select(small, B(1), t2));
}

// c = (theta - sin theta)/theta^3 = (1 - a)/theta^2, the coefficient of hat(phi)^2 in
// J = I + b hat(phi) + c hat(phi)^2, with its series below se3_series_theta2.
template <class B>
RB_KERNEL B se3_jacobian_c(const rodrigues_coefficients<B>& k) {
  using T = typename B::value_type;
  const auto small = k.theta2 < B(se3_series_theta2<T>);
  const B t2 = k.theta2;
  const B series = fma(fma(fma(B(T(-1) / T(362880)), t2, B(T(1) / T(5040))), t2, B(T(-1) / T(120))), t2,
                       B(T(1) / T(6)));
  return select(small, series, (B(1) - k.a) / select(small, B(1), t2));
}

// g = exp(xi theta): R = I + a hat(phi) + b hat(phi)^2, p = J rho (se3_jacobian_c). Any finite phi
// (theta is not limited to pi). A non-finite input makes all 12 outputs non-finite.
template <class B>
RB_KERNEL void se3_exp(const B* xi, B* g) {
  const B* rho = xi;
  const B* phi = xi + 3;
  const auto k = rodrigues(phi[0], phi[1], phi[2]);
  rodrigues_matrix(phi[0], phi[1], phi[2], k.a, k.b, g);
  se3_jacobian_apply(phi, k.b, se3_jacobian_c(k), rho, g + 9);
  const B poison = nonfinite_poison(xi, 6);
  RB_UNROLL for (int i = 0; i < 12; ++i) g[i] += poison;
}

// xi theta = log(g) with theta in [0, pi]: phi = so3_log(R), rho = J^{-1} p with
// J^{-1} = I - hat(phi)/2 + d hat(phi)^2 (d: se3_inverse_jacobian_d). A non-finite input makes all
// 6 outputs non-finite.
template <class B>
RB_KERNEL void se3_log(const B* g, B* xi) {
  B* rho = xi;
  B* phi = xi + 3;
  so3_log(g, phi);
  const auto k = rodrigues(phi[0], phi[1], phi[2]);
  se3_jacobian_apply(phi, B(-0.5), se3_inverse_jacobian_d(k), g + 9, rho);
  const B poison = nonfinite_poison(g, 12);
  RB_UNROLL for (int i = 0; i < 6; ++i) xi[i] += poison;
}

}  // namespace rigidbatch::detail
